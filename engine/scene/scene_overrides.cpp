#include "engine/scene/scene_overrides.h"

#include "engine/core/error.h"
#include "engine/scene/toml_reader.h"

#include <charconv>

namespace texel {

namespace {

std::vector<std::string> splitKey(const std::string& key) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {
        size_t dot = key.find('.', start);
        parts.push_back(key.substr(start, dot - start));
        if (dot == std::string::npos) return parts;
        start = dot + 1;
    }
}

bool parseIndex(const std::string& text, size_t& out) {
    if (text.empty()) return false;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

// TOML basic-string literal for `text`, so a bare word can be re-parsed with a source.
std::string quoted(const std::string& text) {
    static const char* hex = "0123456789ABCDEF";
    std::string out = "\"";
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20 || c == 0x7f) {
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

// Parses VALUE into a one-key document whose nodes are sourced at `where`. Parsed afresh
// for every target because toml++ drops source information when a node is copied.
toml::table parseValue(const std::string& value, const std::string& where) {
    try {
        toml::table doc = toml::parse("v = " + value, std::string_view(where));
        if (doc.size() == 1) return doc;
    } catch (const toml::parse_error&) {
    }
    // Not a single TOML value (e.g. uv-grid, textures/wood.png): the user meant a string.
    try {
        return toml::parse("v = " + quoted(value), std::string_view(where));
    } catch (const toml::parse_error& e) { // quoted() makes any UTF-8 text a valid string
        throw InputError(where + ": " + std::string(e.description()));
    }
}

// Sets `parts[i..]` below `node` to the value of `text`. `done` is the dotted path so far.
void setPath(toml::node& node, const std::vector<std::string>& parts, size_t i,
             const std::string& value, const std::string& where, const std::string& done) {
    const std::string& part = parts[i];
    bool last = i + 1 == parts.size();
    std::string here = done.empty() ? part : done + "." + part;
    if (part.empty()) throw InputError(where + ": empty key segment in '" + here + "'");

    if (toml::table* t = node.as_table()) {
        if (last) {
            toml::table doc = parseValue(value, where);
            doc["v"].node()->visit([&](auto& v) { t->insert_or_assign(part, std::move(v)); });
            return;
        }
        if (!t->contains(part)) {
            size_t unused = 0;
            // "light.0.type" on a scene without lights starts the array rather than a table.
            if (parseIndex(parts[i + 1], unused))
                t->insert(part, toml::array{});
            else
                t->insert(part, toml::table{});
        }
        setPath(*t->get(part), parts, i + 1, value, where, here);
        return;
    }
    if (toml::array* a = node.as_array()) {
        size_t index = 0;
        if (!parseIndex(part, index))
            throw InputError(where + ": '" + done + "' is an array; expected an index, got '" +
                             part + "' (e.g. " + done + ".0)");
        if (index > a->size())
            throw InputError(where + ": index " + part + " is past the end of '" + done + "' (" +
                             std::to_string(a->size()) + " elements)");
        if (index == a->size()) a->push_back(toml::table{}); // appending, e.g. a second light
        if (last) {
            toml::table doc = parseValue(value, where);
            doc["v"].node()->visit([&](auto& v) { a->replace(a->begin() + index, std::move(v)); });
            return;
        }
        setPath(*a->get(index), parts, i + 1, value, where, here);
        return;
    }
    throw InputError(where + ": '" + done + "' is a value of type " +
                     std::string(tomlTypeName(node)) + ", not a table, so it has no key '" + part +
                     "'");
}

void applyOne(toml::table& root, const std::string& text) {
    std::string where = "--set " + text;
    // TOML text is UTF-8: toml++ would throw its own parse error from the string fallback.
    if (!isValidUtf8(text)) throw InputError(where + ": not valid UTF-8");
    size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(where + ": malformed override, expected KEY=VALUE (e.g. camera.fov=40)");
    std::string key = text.substr(0, eq);
    std::string value = text.substr(eq + 1);
    if (key.find('[') != std::string::npos)
        throw InputError(where + ": write array indices as dotted numbers (light.0.intensity), "
                                 "not brackets");
    std::vector<std::string> parts = splitKey(key);

    if (parts[0] == "material") {
        if (parts.size() < 2)
            throw InputError(where + ": 'material' needs a key, e.g. material.texture=uv-grid");
        toml::array* meshes = root["mesh"].as_array();
        // Silently setting nothing would hide a mistake (a key that is never checked).
        if (!meshes || meshes->empty())
            throw InputError(where + ": the scene has no meshes, so no material to set");
        std::vector<std::string> rest(parts.begin() + 1, parts.end());
        for (size_t m = 0; m < meshes->size(); ++m) {
            toml::table* mesh = meshes->get(m)->as_table();
            if (!mesh) continue; // the converter reports the malformed mesh list
            std::string prefix = "mesh." + std::to_string(m);
            if (!mesh->contains("material")) mesh->insert("material", toml::table{});
            setPath(*mesh->get("material"), rest, 0, value, where, prefix + ".material");
        }
        return;
    }
    setPath(root, parts, 0, value, where, "");
}

} // namespace

void applyOverrides(toml::table& root, const std::vector<std::string>& overrides) {
    for (const std::string& text : overrides)
        applyOne(root, text);
}

} // namespace texel
