#pragma once
// Small glTF files written by tests, their buffers embedded as data: URIs (base64), so a test
// needs no file beside the .gltf text: the loader's unit tests and the conformance tests that
// draw a glTF primitive (the planar mirror).
#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

namespace texel::test {

inline std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = uint32_t(bytes[i]) << 16 |
                           (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
        out += table[n >> 18 & 63];
        out += table[n >> 12 & 63];
        out += i + 1 < bytes.size() ? table[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? table[n & 63] : '=';
    }
    return out;
}

// `values`' bytes, in the machine's order (little-endian, as glTF's buffers are), after `buf`.
template <class T> void append(std::vector<unsigned char>& buf, std::initializer_list<T> values) {
    for (T v : values) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof v);
        buf.insert(buf.end(), b, b + sizeof v);
    }
}

// A one-node, one-primitive glTF: float POSITION and NORMAL (one per vertex, the positions'
// min and max given, as the format asks) and u8 triangle-list indices; `node` is more of the
// node's JSON after its "mesh" (e.g. `,"rotation":[...]`).
inline std::string trianglesGltf(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec3>& normals,
                                 const std::vector<uint8_t>& indices, const std::string& node = "") {
    std::vector<unsigned char> buf;
    glm::vec3 lo(positions.front()), hi(positions.front());
    for (glm::vec3 p : positions) {
        append<float>(buf, {p.x, p.y, p.z});
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (glm::vec3 n : normals)
        append<float>(buf, {n.x, n.y, n.z});
    const size_t vertexBytes = 12 * positions.size();
    buf.insert(buf.end(), indices.begin(), indices.end());
    while (buf.size() % 4)
        buf.push_back(0);
    const auto num = [](float v) { return std::to_string(v); };
    const std::string count = std::to_string(positions.size());
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0)" +
           node + R"(}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2}]}],
 "buffers":[{"byteLength":)" +
           std::to_string(buf.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
           base64(buf) + R"("}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
           std::to_string(vertexBytes) + R"(},{"buffer":0,"byteOffset":)" +
           std::to_string(vertexBytes) + R"(,"byteLength":)" + std::to_string(vertexBytes) +
           R"(},{"buffer":0,"byteOffset":)" + std::to_string(2 * vertexBytes) +
           R"(,"byteLength":)" + std::to_string(indices.size()) + R"(}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":)" +
           count + R"(,"type":"VEC3","min":[)" + num(lo.x) + "," + num(lo.y) + "," + num(lo.z) +
           R"(],"max":[)" + num(hi.x) + "," + num(hi.y) + "," + num(hi.z) + R"(]},
              {"bufferView":1,"componentType":5126,"count":)" +
           count + R"(,"type":"VEC3"},
              {"bufferView":2,"componentType":5121,"count":)" +
           std::to_string(indices.size()) + R"(,"type":"SCALAR"}]})";
}

} // namespace texel::test
