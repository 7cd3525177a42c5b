#pragma once
// The quad grid both glTF benchmarks use (texel-bench-gltf: the load time in gltf_load_bench.cpp,
// the draws in gltf_draw_bench.cpp), written here as a .glb so the two read the same file shape.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace texel::bench {

template <class T> void appendValue(std::string& b, const T& v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// A `quads` x `quads` grid over [0, 1]^2 in the x-z plane (2 quads^2 triangles, normals +y, uv =
// the x-z position) as `split` x `split` primitives of one mesh (split divides quads), each a
// patch with its own positions, normals, uvs and u32 indices. split 1: one primitive.
inline void writeGridGlb(uint32_t quads, uint32_t split, const std::filesystem::path& path) {
    const uint32_t side = quads / split, verts = (side + 1) * (side + 1);
    std::string bin, views, accessors, primitives;
    auto view = [&](size_t offset, size_t length) {
        views += std::string(views.empty() ? "" : ",") + R"({"buffer":0,"byteOffset":)" +
                 std::to_string(offset) + R"(,"byteLength":)" + std::to_string(length) + "}";
    };
    uint32_t accessor = 0;
    for (uint32_t pj = 0; pj < split; ++pj)
        for (uint32_t pi = 0; pi < split; ++pi) {
            const size_t p = bin.size();
            for (uint32_t j = 0; j <= side; ++j)
                for (uint32_t i = 0; i <= side; ++i) {
                    appendValue(bin, float(pi * side + i) / quads);
                    appendValue(bin, 0.0f);
                    appendValue(bin, float(pj * side + j) / quads);
                }
            const size_t n = bin.size();
            for (uint32_t k = 0; k < verts; ++k) {
                appendValue(bin, 0.0f);
                appendValue(bin, 1.0f);
                appendValue(bin, 0.0f);
            }
            const size_t t = bin.size();
            for (uint32_t j = 0; j <= side; ++j)
                for (uint32_t i = 0; i <= side; ++i) {
                    appendValue(bin, float(pi * side + i) / quads);
                    appendValue(bin, float(pj * side + j) / quads);
                }
            const size_t x = bin.size();
            for (uint32_t j = 0; j < side; ++j)
                for (uint32_t i = 0; i < side; ++i) {
                    const uint32_t a = j * (side + 1) + i, b = a + 1, c = a + side + 1, d = c + 1;
                    for (uint32_t v : {a, c, b, b, c, d})
                        appendValue(bin, v);
                }
            view(p, n - p);
            view(n, t - n);
            view(t, x - t);
            view(x, bin.size() - x);
            const std::string count = std::to_string(verts);
            accessors += std::string(accessors.empty() ? "" : ",") + R"({"bufferView":)" +
                         std::to_string(accessor) + R"(,"componentType":5126,"count":)" + count +
                         R"(,"type":"VEC3"},{"bufferView":)" + std::to_string(accessor + 1) +
                         R"(,"componentType":5126,"count":)" + count +
                         R"(,"type":"VEC3"},{"bufferView":)" + std::to_string(accessor + 2) +
                         R"(,"componentType":5126,"count":)" + count +
                         R"(,"type":"VEC2"},{"bufferView":)" + std::to_string(accessor + 3) +
                         R"(,"componentType":5125,"count":)" +
                         std::to_string(size_t(side) * side * 6) + R"(,"type":"SCALAR"})";
            primitives += std::string(primitives.empty() ? "" : ",") +
                          R"({"attributes":{"POSITION":)" + std::to_string(accessor) +
                          R"(,"NORMAL":)" + std::to_string(accessor + 1) + R"(,"TEXCOORD_0":)" +
                          std::to_string(accessor + 2) + R"(},"indices":)" +
                          std::to_string(accessor + 3) + "}";
            accessor += 4;
        }
    std::string json =
        R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
        R"("meshes":[{"primitives":[)" +
        primitives + R"(]}],"buffers":[{"byteLength":)" + std::to_string(bin.size()) +
        R"(}],"bufferViews":[)" + views + R"(],"accessors":[)" + accessors + "]}";
    // GLB (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header, then the JSON chunk padded
    // with spaces and the BIN chunk, each with its length and type.
    while (json.size() % 4)
        json += ' ';
    std::string glb = "glTF";
    appendValue(glb, uint32_t(2));
    appendValue(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    appendValue(glb, uint32_t(json.size()));
    glb += "JSON" + json;
    appendValue(glb, uint32_t(bin.size()));
    glb += std::string("BIN\0", 4) + bin;
    std::ofstream(path, std::ios::binary) << glb;
}

} // namespace texel::bench
