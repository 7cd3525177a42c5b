#include "engine/scene/toml_reader.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace texel {

namespace {

// Every scene number's magnitude bound: far below float's 3.4e38, so sums, squares and matrix
// products of scene values (a translate times a scale, a squared distance) stay finite.
constexpr double kMaxSceneNumber = 1e9;

// Located text of a node that carries its own source, or empty.
std::string ownLocation(const toml::node& node) {
    const toml::source_region& src = node.source();
    if (!src.path || src.path->empty()) return {};
    // Overrides are parsed with "--set KEY=VALUE" as their path; a line number would mislead.
    if (src.path->rfind("--set ", 0) == 0) return *src.path;
    return *src.path + ":" + std::to_string(src.begin.line);
}

std::string descendantLocation(const toml::node& node) {
    std::string own = ownLocation(node);
    if (!own.empty()) return own;
    if (const toml::table* t = node.as_table()) {
        for (const auto& [key, child] : *t) {
            std::string found = descendantLocation(child);
            if (!found.empty()) return found;
        }
    } else if (const toml::array* a = node.as_array()) {
        for (const toml::node& child : *a) {
            std::string found = descendantLocation(child);
            if (!found.empty()) return found;
        }
    }
    return {};
}

} // namespace

std::string locateNode(const toml::node& node, const std::string& fallback) {
    std::string found = descendantLocation(node);
    return found.empty() ? fallback : found;
}

double tomlNumber(const toml::node& n) {
    if (const toml::value<int64_t>* i = n.as_integer()) return static_cast<double>(i->get());
    return n.as_floating_point()->get();
}

std::string_view tomlTypeName(const toml::node& node) {
    switch (node.type()) {
    case toml::node_type::table:
        return "table";
    case toml::node_type::array:
        return "array";
    case toml::node_type::string:
        return "string";
    case toml::node_type::integer:
        return "integer";
    case toml::node_type::floating_point:
        return "float";
    case toml::node_type::boolean:
        return "boolean";
    case toml::node_type::date:
        return "date";
    case toml::node_type::time:
        return "time";
    case toml::node_type::date_time:
        return "date-time";
    default:
        return "nothing";
    }
}

std::string formatNumber(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string joinNames(const std::vector<std::string_view>& names) {
    std::string out;
    for (std::string_view n : names) {
        if (!out.empty()) out += ", ";
        out += n;
    }
    return out;
}

std::string joinNames(const std::vector<std::string>& names) {
    return joinNames(std::vector<std::string_view>(names.begin(), names.end()));
}

TableReader::TableReader(const toml::table& table, std::string prefix,
                         std::vector<std::string_view> known, std::string fallback)
    : TableReader(table, std::move(prefix), std::move(known), std::move(fallback), true) {}

TableReader TableReader::allowingOthers(const toml::table& table, std::string prefix,
                                        std::vector<std::string_view> known, std::string fallback) {
    return TableReader(table, std::move(prefix), std::move(known), std::move(fallback), false);
}

std::vector<std::string> TableReader::otherKeys() const {
    std::vector<std::string> out;
    for (const auto& [key, value] : table_)
        if (std::find(known_.begin(), known_.end(), key.str()) == known_.end())
            out.emplace_back(key.str());
    return out;
}

std::string TableReader::locate(std::string_view key) const {
    const toml::node* n = table_.get(key);
    return n ? locateNode(*n, fallback_) : locateNode(table_, fallback_);
}

TableReader::TableReader(const toml::table& table, std::string prefix,
                         std::vector<std::string_view> known, std::string fallback, bool strict)
    : table_(table), known_(known), prefix_(std::move(prefix)), fallback_(std::move(fallback)) {
    for (const auto& [key, value] : table_) {
        if (!strict) break;
        bool ok = false;
        for (std::string_view k : known)
            ok = ok || key.str() == k;
        if (ok) continue;
        // The key's own source is exact for file keys; override-made keys have none.
        std::string where = ownLocation(value);
        if (where.empty() && key.source().path && !key.source().path->empty())
            where = *key.source().path + ":" + std::to_string(key.source().begin.line);
        if (where.empty()) where = locateNode(value, fallback_);
        throw InputError(where + ": unknown key '" + dotted(key.str()) +
                         "' (known: " + joinNames(known) + ")");
    }
}

std::string TableReader::dotted(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TableReader::fail(std::string_view key, const std::string& what) const {
    const toml::node* n = table_.get(key);
    std::string where = n ? locateNode(*n, fallback_) : locateNode(table_, fallback_);
    throw InputError(where + ": '" + dotted(key) + "' " + what);
}

void TableReader::failTable(const std::string& what) const {
    std::string label = prefix_.empty() ? "scene" : "'" + prefix_ + "'";
    throw InputError(locateNode(table_, fallback_) + ": " + label + " " + what);
}

bool TableReader::number(std::string_view key, float& out) const {
    if (!has(key)) return false;
    const toml::node& n = node(key);
    if (!n.is_number()) fail(key, "must be a number, got " + std::string(tomlTypeName(n)));
    const double v = tomlNumber(n);
    // One place for every scene number: nan and inf pass range checks written as comparisons.
    if (!std::isfinite(v) || !std::isfinite(static_cast<float>(v)))
        fail(key, "must be a finite number, got " + formatNumber(v));
    if (std::abs(v) > kMaxSceneNumber)
        fail(key, "must be within -1e9..1e9, got " + formatNumber(v));
    out = static_cast<float>(v);
    return true;
}

bool TableReader::integer(std::string_view key, uint32_t& out) const {
    if (!has(key)) return false;
    const toml::node& n = node(key);
    if (!n.is_integer()) fail(key, "must be an integer, got " + std::string(tomlTypeName(n)));
    int64_t v = n.as_integer()->get();
    if (v < 0 || v > int64_t(UINT32_MAX))
        fail(key, "must be a non-negative 32-bit integer, got " + std::to_string(v));
    out = static_cast<uint32_t>(v);
    return true;
}

bool TableReader::string(std::string_view key, std::string& out) const {
    if (!has(key)) return false;
    const toml::node& n = node(key);
    if (!n.is_string()) fail(key, "must be a string, got " + std::string(tomlTypeName(n)));
    out = n.as_string()->get();
    return true;
}

void TableReader::numbers(std::string_view key, float* out, size_t count) const {
    const toml::node& n = node(key);
    const toml::array* a = n.as_array();
    std::string expected = "must be an array of " + std::to_string(count) + " numbers";
    if (!a) fail(key, expected + ", got " + std::string(tomlTypeName(n)));
    if (a->size() != count)
        fail(key, expected + ", got " + std::to_string(a->size()) + " elements");
    for (size_t i = 0; i < count; ++i) {
        const toml::node& e = *a->get(i);
        if (!e.is_number())
            fail(key, expected + ", element " + std::to_string(i) + " is " +
                          std::string(tomlTypeName(e)));
        const double v = tomlNumber(e);
        if (!std::isfinite(v) || !std::isfinite(static_cast<float>(v)))
            fail(key, expected + ", element " + std::to_string(i) + " is " + formatNumber(v) +
                          " (not a finite number)");
        if (std::abs(v) > kMaxSceneNumber)
            fail(key, expected + ", element " + std::to_string(i) + " is " + formatNumber(v) +
                          " (beyond -1e9..1e9)");
        out[i] = static_cast<float>(v);
    }
}

bool TableReader::vec2(std::string_view key, glm::vec2& out) const {
    if (!has(key)) return false;
    float v[2];
    numbers(key, v, 2);
    out = glm::vec2(v[0], v[1]);
    return true;
}

bool TableReader::vec3(std::string_view key, glm::vec3& out) const {
    if (!has(key)) return false;
    float v[3];
    numbers(key, v, 3);
    out = glm::vec3(v[0], v[1], v[2]);
    return true;
}

const toml::table* TableReader::table(std::string_view key) const {
    if (!has(key)) return nullptr;
    const toml::node& n = node(key);
    if (!n.is_table()) fail(key, "must be a table, got " + std::string(tomlTypeName(n)));
    return n.as_table();
}

const toml::array* TableReader::tableArray(std::string_view key) const {
    if (!has(key)) return nullptr;
    const toml::node& n = node(key);
    std::string expected = "must be an array of tables ([[" + dotted(key) + "]]), got ";
    const toml::array* a = n.as_array();
    if (!a) fail(key, expected + std::string(tomlTypeName(n)));
    for (size_t i = 0; i < a->size(); ++i) {
        const toml::node& e = *a->get(i);
        // Point at the element: an override may have replaced just that one.
        if (!e.is_table())
            throw InputError(locateNode(e, locateNode(n, fallback_)) + ": '" + dotted(key) + "' " +
                             expected + std::string(tomlTypeName(e)) + " at index " +
                             std::to_string(i));
    }
    return a;
}

} // namespace texel
