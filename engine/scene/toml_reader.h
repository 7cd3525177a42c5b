#pragma once
// Strict, typed access to one TOML table for the scene converter.
// Every table declares its known keys up front so a typo is reported instead of ignored,
// and every failure becomes a one-line InputError naming where the value came from and its
// full dotted key (the same spelling --set accepts, e.g. "mesh.0.material.texture").
#include <glm/glm.hpp>
#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace texel {

// "scene.toml:12" for a node parsed from a file, "--set camera.fov=abc" for an override
// (overrides are parsed with that text as their source path). Nodes without a source
// (tables created by an override) borrow it from their first child; else `fallback`.
std::string locateNode(const toml::node& node, const std::string& fallback);

// TOML's own word for a node's type, for "expected a number, got string" messages.
std::string_view tomlTypeName(const toml::node& node);

// A number node's value as a double. toml++'s value<double>() is empty for an integer beyond
// 2^53 (not exactly representable); here such an integer rounds, and the range checks that
// follow refuse it with a message instead of an empty optional's exception. `n` must be a number.
double tomlNumber(const toml::node& n);

class TableReader {
  public:
    // `prefix` is the table's dotted name ("" for the root, "mesh.0" for the first mesh).
    // Throws InputError at once if the table holds a key outside `known`.
    TableReader(const toml::table& table, std::string prefix, std::vector<std::string_view> known,
                std::string fallback);
    // Keys outside `known` are not an error here: otherKeys() hands them to the caller (a
    // material's technique parameters, checked against the technique's declaration later).
    static TableReader allowingOthers(const toml::table& table, std::string prefix,
                                      std::vector<std::string_view> known, std::string fallback);
    std::vector<std::string> otherKeys() const;
    const toml::node& at(std::string_view key) const { return node(key); }
    // Where the key's value came from ("scene.toml:12", "--set KEY=VALUE").
    std::string locate(std::string_view key) const;

    // Each reader leaves `out` untouched and returns false when the key is absent.
    bool number(std::string_view key, float& out) const; // integer or float
    bool integer(std::string_view key, uint32_t& out) const;
    bool string(std::string_view key, std::string& out) const;
    bool vec2(std::string_view key, glm::vec2& out) const;
    bool vec3(std::string_view key, glm::vec3& out) const;
    const toml::table* table(std::string_view key) const;      // null when absent
    const toml::array* tableArray(std::string_view key) const; // array of tables ([[key]])

    bool has(std::string_view key) const { return table_.contains(key); }
    std::string dotted(std::string_view key) const;
    const std::string& prefix() const { return prefix_; }
    const std::string& fallback() const { return fallback_; }

    // "LOCATION: 'prefix.key' <what>" located at the key's value.
    [[noreturn]] void fail(std::string_view key, const std::string& what) const;
    // "LOCATION: 'prefix' <what>" located at the table itself.
    [[noreturn]] void failTable(const std::string& what) const;

  private:
    TableReader(const toml::table& table, std::string prefix, std::vector<std::string_view> known,
                std::string fallback, bool strict);
    const toml::node& node(std::string_view key) const { return *table_.get(key); }
    void numbers(std::string_view key, float* out, size_t count) const;

    const toml::table& table_;
    std::vector<std::string_view> known_;
    std::string prefix_;
    std::string fallback_;
};

// Shortest readable text for a number in a message ("200", "0.5").
std::string formatNumber(double value);
// "a, b, c" for the "(known: ...)" parts of messages.
std::string joinNames(const std::vector<std::string_view>& names);
std::string joinNames(const std::vector<std::string>& names);

} // namespace texel
