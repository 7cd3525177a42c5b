#include "engine/mesh/gltf_schema.h"

#include "engine/core/error.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <functional>

namespace texel::gltf {
namespace {

using json = nlohmann::json;

uint32_t le32(const std::string& b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v; // x86-64 is little-endian, as .glb
}

class Checker {
  public:
    explicit Checker(std::string file) : file_(std::move(file)) {}

    void root(const json& j) {
        if (!j.is_object()) fail("the file", "must be a JSON object", j);
        object(j, "", [&](const std::string& p, const json& o) {
            uintKey(o, p, "scene");
            arrayOf(o, p, "scenes", [&](const std::string& q, const json& s) {
                uintArray(s, q, "nodes");
                stringKey(s, q, "name");
            });
            arrayOf(o, p, "nodes", [&](const std::string& q, const json& n) { node(q, n); });
            arrayOf(o, p, "meshes", [&](const std::string& q, const json& m) { mesh(q, m); });
            arrayOf(o, p, "materials",
                    [&](const std::string& q, const json& m) { material(q, m); });
            arrayOf(o, p, "textures", [&](const std::string& q, const json& t) {
                uintKey(t, q, "sampler");
                uintKey(t, q, "source");
                stringKey(t, q, "name");
            });
            arrayOf(o, p, "images", [&](const std::string& q, const json& i) {
                stringKey(i, q, "uri");
                stringKey(i, q, "mimeType");
                uintKey(i, q, "bufferView");
            });
            arrayOf(o, p, "samplers", [&](const std::string& q, const json& s) {
                for (const char* k : {"magFilter", "minFilter", "wrapS", "wrapT"})
                    uintKey(s, q, k);
            });
            arrayOf(o, p, "accessors",
                    [&](const std::string& q, const json& a) { accessor(q, a); });
            arrayOf(o, p, "bufferViews", [&](const std::string& q, const json& v) {
                uintKey(v, q, "buffer", true);
                uintKey(v, q, "byteLength", true);
                for (const char* k : {"byteOffset", "byteStride", "target"})
                    uintKey(v, q, k);
            });
            arrayOf(o, p, "cameras", [&](const std::string& q, const json& c) {
                stringKey(c, q, "type", true);
                objectKey(c, q, "perspective", [&](const std::string& r, const json& v) {
                    for (const char* k : {"aspectRatio", "yfov", "znear", "zfar"})
                        numberKey(v, r, k);
                });
            });
            arrayOf(o, p, "buffers", [&](const std::string& q, const json& b) {
                stringKey(b, q, "uri");
                uintKey(b, q, "byteLength", true);
            });
        });
        views(j);
    }

    // Every buffer view within its buffer's byteLength (tinygltf makes each buffer's data
    // exactly that long or fails), and every image's buffer view one that exists: tinygltf
    // hands an image's view to the image loader without checking either.
    void views(const json& j) {
        const json empty = json::array();
        const json& buffers = j.contains("buffers") ? j["buffers"] : empty;
        const json& views = j.contains("bufferViews") ? j["bufferViews"] : empty;
        for (size_t i = 0; i < views.size(); ++i) {
            const json& v = views[i];
            const std::string path = "bufferViews[" + std::to_string(i) + "]";
            const uint64_t buffer = v["buffer"].get<uint64_t>();
            if (buffer >= buffers.size())
                throw InputError(file_ + ": '" + path + ".buffer' names buffer " +
                                 std::to_string(buffer) + ", which does not exist");
            const uint64_t size = buffers[buffer]["byteLength"].get<uint64_t>();
            const uint64_t offset = v.value("byteOffset", uint64_t(0));
            const uint64_t length = v["byteLength"].get<uint64_t>();
            if (offset > size || length > size - offset)
                throw InputError(file_ + ": '" + path + "' (" + std::to_string(length) +
                                 " bytes at " + std::to_string(offset) + ") reaches past buffer " +
                                 std::to_string(buffer) + "'s " + std::to_string(size) + " bytes");
        }
        if (!j.contains("images")) return;
        for (size_t i = 0; i < j["images"].size(); ++i) {
            const json& image = j["images"][i];
            if (image.contains("bufferView") && image["bufferView"].get<uint64_t>() >= views.size())
                throw InputError(file_ + ": 'images[" + std::to_string(i) +
                                 "].bufferView' names a buffer view that does not exist");
        }
    }

  private:
    using Visit = std::function<void(const std::string&, const json&)>;

    [[noreturn]] void fail(const std::string& path, const std::string& what,
                           const json& got) const {
        throw InputError(file_ + ": '" + path + "' " + what + ", got " + got.type_name());
    }
    static std::string at(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

    // An object (its `extensions`, if any, must map names to objects), then `visit`.
    void object(const json& j, const std::string& path, const Visit& visit) {
        if (!j.is_object()) fail(path, "must be an object", j);
        if (auto e = j.find("extensions"); e != j.end()) {
            if (!e->is_object()) fail(at(path, "extensions"), "must be an object", *e);
            for (auto it = e->begin(); it != e->end(); ++it)
                if (!it->is_object())
                    fail(at(path, "extensions." + it.key()), "must be an object", *it);
        }
        visit(path, j);
    }
    void objectKey(const json& o, const std::string& path, const char* key, const Visit& visit,
                   bool required = false) {
        auto it = o.find(key);
        if (it == o.end()) {
            if (required) throw InputError(file_ + ": '" + at(path, key) + "' is required");
            return;
        }
        object(*it, at(path, key), visit);
    }
    void arrayOf(const json& o, const std::string& path, const char* key, const Visit& visit,
                 bool required = false) {
        auto it = o.find(key);
        if (it == o.end()) {
            if (required) throw InputError(file_ + ": '" + at(path, key) + "' is required");
            return;
        }
        if (!it->is_array()) fail(at(path, key), "must be an array", *it);
        for (size_t i = 0; i < it->size(); ++i)
            object((*it)[i], at(path, key) + "[" + std::to_string(i) + "]", visit);
    }
    void uintKey(const json& o, const std::string& path, const char* key, bool required = false) {
        auto it = o.find(key);
        if (it == o.end()) {
            if (required) throw InputError(file_ + ": '" + at(path, key) + "' is required");
            return;
        }
        if (!it->is_number_unsigned()) fail(at(path, key), "must be a non-negative integer", *it);
    }
    void numberKey(const json& o, const std::string& path, const char* key) {
        auto it = o.find(key);
        if (it != o.end() && !it->is_number()) fail(at(path, key), "must be a number", *it);
    }
    void boolKey(const json& o, const std::string& path, const char* key) {
        auto it = o.find(key);
        if (it != o.end() && !it->is_boolean()) fail(at(path, key), "must be true or false", *it);
    }
    void stringKey(const json& o, const std::string& path, const char* key, bool required = false) {
        auto it = o.find(key);
        if (it == o.end()) {
            if (required) throw InputError(file_ + ": '" + at(path, key) + "' is required");
            return;
        }
        if (!it->is_string()) fail(at(path, key), "must be a string", *it);
    }
    // An array of numbers (of `size` elements, if given); `unsignedInts` for index arrays.
    void numbers(const json& o, const std::string& path, const char* key, size_t size,
                 bool unsignedInts = false) {
        auto it = o.find(key);
        if (it == o.end()) return;
        if (!it->is_array()) fail(at(path, key), "must be an array", *it);
        if (size && it->size() != size)
            throw InputError(file_ + ": '" + at(path, key) + "' must have " + std::to_string(size) +
                             " elements, got " + std::to_string(it->size()));
        for (size_t i = 0; i < it->size(); ++i) {
            const json& v = (*it)[i];
            if (unsignedInts ? !v.is_number_unsigned() : !v.is_number())
                fail(at(path, key) + "[" + std::to_string(i) + "]",
                     unsignedInts ? "must be a non-negative integer" : "must be a number", v);
        }
    }
    void uintArray(const json& o, const std::string& path, const char* key) {
        numbers(o, path, key, 0, true);
    }

    void node(const std::string& p, const json& n) {
        uintArray(n, p, "children");
        for (const char* k : {"mesh", "camera", "skin"})
            uintKey(n, p, k);
        numbers(n, p, "matrix", 16);
        numbers(n, p, "translation", 3);
        numbers(n, p, "rotation", 4);
        numbers(n, p, "scale", 3);
        numbers(n, p, "weights", 0);
        stringKey(n, p, "name");
    }
    void mesh(const std::string& p, const json& m) {
        stringKey(m, p, "name");
        numbers(m, p, "weights", 0);
        arrayOf(
            m, p, "primitives",
            [&](const std::string& q, const json& prim) {
                objectKey(
                    prim, q, "attributes",
                    [&](const std::string& r, const json& a) {
                        for (auto it = a.begin(); it != a.end(); ++it)
                            if (it.key() != "extensions" && it.key() != "extras")
                                uintKey(a, r, it.key().c_str());
                    },
                    true);
                for (const char* k : {"indices", "material", "mode"})
                    uintKey(prim, q, k);
            },
            true);
    }
    void textureInfo(const json& o, const std::string& p, const char* key,
                     const std::function<void(const std::string&, const json&)>& more = {}) {
        objectKey(o, p, key, [&](const std::string& q, const json& t) {
            uintKey(t, q, "index", true);
            uintKey(t, q, "texCoord");
            if (more) more(q, t);
        });
    }
    void material(const std::string& p, const json& m) {
        stringKey(m, p, "name");
        objectKey(m, p, "pbrMetallicRoughness", [&](const std::string& q, const json& pbr) {
            numbers(pbr, q, "baseColorFactor", 4);
            textureInfo(pbr, q, "baseColorTexture");
            textureInfo(pbr, q, "metallicRoughnessTexture");
            numberKey(pbr, q, "metallicFactor");
            numberKey(pbr, q, "roughnessFactor");
        });
        textureInfo(m, p, "normalTexture",
                    [&](const std::string& q, const json& t) { numberKey(t, q, "scale"); });
        textureInfo(m, p, "occlusionTexture",
                    [&](const std::string& q, const json& t) { numberKey(t, q, "strength"); });
        textureInfo(m, p, "emissiveTexture");
        numbers(m, p, "emissiveFactor", 3);
        stringKey(m, p, "alphaMode");
        numberKey(m, p, "alphaCutoff");
        boolKey(m, p, "doubleSided");
    }
    void accessor(const std::string& p, const json& a) {
        for (const char* k : {"bufferView", "byteOffset"})
            uintKey(a, p, k);
        uintKey(a, p, "componentType", true);
        uintKey(a, p, "count", true);
        stringKey(a, p, "type", true);
        boolKey(a, p, "normalized");
        numbers(a, p, "min", 0);
        numbers(a, p, "max", 0);
        objectKey(a, p, "sparse", [](const std::string&, const json&) {});
    }

    std::string file_;
};

} // namespace

std::string jsonOf(const std::string& bytes, const std::string& file) {
    if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return bytes;
    // .glb (glTF 2.0 spec 4.4): a 12-byte header (magic, version, length), then chunks of
    // (length, type, data); the first is the JSON.
    auto fail = [&](const std::string& why) {
        throw InputError(file + ": not a valid .glb: " + why);
    };
    if (bytes.size() < 20) fail("shorter than its header and first chunk header");
    if (le32(bytes, 4) != 2) fail("version " + std::to_string(le32(bytes, 4)) + ", expected 2");
    if (le32(bytes, 8) != bytes.size())
        fail("its header says " + std::to_string(le32(bytes, 8)) + " bytes, the file has " +
             std::to_string(bytes.size()));
    const uint32_t length = le32(bytes, 12);
    if (le32(bytes, 16) != 0x4E4F534Au) fail("its first chunk is not JSON");
    if (length > bytes.size() - 20)
        fail("its JSON chunk's length " + std::to_string(length) + " reaches past the file");
    return bytes.substr(20, length);
}

void checkSchema(const std::string& text, const std::string& file) {
    const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) throw InputError(file + ": not valid JSON");
    Checker(file).root(j);
}

} // namespace texel::gltf
