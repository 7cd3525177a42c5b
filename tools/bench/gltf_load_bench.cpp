// glTF load time against the OBJ path on the same geometry (issue 23's performance part, CPU
// side only): 2CylinderEngine.glb (Debian's assimp-testmodels) and a 1M-triangle grid .glb made
// here, each also written as an OBJ of the same world-space triangles, positions, normals and
// uvs (both loaders then make tangents from the uvs). The GPU half (frame time against
// primitive count) is gltf_draw_bench.cpp.
#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/obj_loader.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace texel {

// gltf_draw_bench.cpp: the GPU half.
void registerGltfDrawBenchmarks();
void printGltfDrawRatios();

namespace {

namespace fs = std::filesystem;

const fs::path kEngine =
    "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

fs::path benchDir() {
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / "texel_gltf_bench";
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

// The model's draws as one OBJ (world space), the same triangles the glTF path loads.
void writeObj(const GltfModel& model, const fs::path& path) {
    std::ofstream out(path);
    size_t base = 1;
    for (const GltfDraw& d : model.draws) {
        const Mesh& mesh = model.meshes[d.mesh];
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(d.transform)));
        for (const Vertex& v : mesh.vertices) {
            const glm::vec3 p(d.transform * glm::vec4(v.position, 1.0f));
            const glm::vec3 n = glm::normalize(normalMatrix * v.normal);
            out << "v " << p.x << ' ' << p.y << ' ' << p.z << "\nvn " << n.x << ' ' << n.y << ' '
                << n.z << "\nvt " << v.uv.x << ' ' << 1.0f - v.uv.y << '\n';
        }
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            out << 'f';
            for (int k = 0; k < 3; ++k) {
                const size_t i = base + mesh.indices[t + size_t(k)];
                out << ' ' << i << '/' << i << '/' << i;
            }
            out << '\n';
        }
        base += mesh.vertices.size();
    }
}

template <class T> void put(std::string& b, const T& v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// An n x n quad grid (2 n^2 triangles) with positions, normals, uvs and u32 indices, as .glb.
void writeGridGlb(uint32_t n, const fs::path& path) {
    std::string bin;
    const uint32_t verts = (n + 1) * (n + 1);
    for (uint32_t j = 0; j <= n; ++j)
        for (uint32_t i = 0; i <= n; ++i) {
            put(bin, float(i) / n);
            put(bin, 0.0f);
            put(bin, float(j) / n);
        }
    for (uint32_t k = 0; k < verts; ++k) {
        put(bin, 0.0f);
        put(bin, 1.0f);
        put(bin, 0.0f);
    }
    for (uint32_t j = 0; j <= n; ++j)
        for (uint32_t i = 0; i <= n; ++i) {
            put(bin, float(i) / n);
            put(bin, float(j) / n);
        }
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            for (uint32_t x : {a, c, b, b, c, d})
                put(bin, x);
        }
    const size_t p = size_t(verts) * 12, t = size_t(verts) * 8, idx = size_t(n) * n * 24;
    std::string json =
        R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3}]}],)"
        R"("buffers":[{"byteLength":)" +
        std::to_string(bin.size()) + R"(}],"bufferViews":[)" +
        R"({"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(p) + "}," +
        R"({"buffer":0,"byteOffset":)" + std::to_string(p) + R"(,"byteLength":)" +
        std::to_string(p) + "}," + R"({"buffer":0,"byteOffset":)" + std::to_string(2 * p) +
        R"(,"byteLength":)" + std::to_string(t) + "}," + R"({"buffer":0,"byteOffset":)" +
        std::to_string(2 * p + t) + R"(,"byteLength":)" + std::to_string(idx) + "}]," +
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(verts) +
        R"(,"type":"VEC3"},{"bufferView":1,"componentType":5126,"count":)" + std::to_string(verts) +
        R"(,"type":"VEC3"},{"bufferView":2,"componentType":5126,"count":)" + std::to_string(verts) +
        R"(,"type":"VEC2"},{"bufferView":3,"componentType":5125,"count":)" +
        std::to_string(size_t(n) * n * 6) + R"(,"type":"SCALAR"}]})";
    while (json.size() % 4)
        json += ' ';
    std::string glb = "glTF";
    put(glb, uint32_t(2));
    put(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put(glb, uint32_t(json.size()));
    glb += "JSON" + json;
    put(glb, uint32_t(bin.size()));
    glb += std::string("BIN\0", 4) + bin;
    std::ofstream(path, std::ios::binary) << glb;
}

// The files, written once: name -> (glb, obj).
const std::map<std::string, std::pair<fs::path, fs::path>>& cases() {
    static const auto files = [] {
        std::map<std::string, std::pair<fs::path, fs::path>> f;
        if (fs::exists(kEngine)) {
            const fs::path obj = benchDir() / "2CylinderEngine.obj";
            writeObj(loadGltf(kEngine), obj);
            f["2CylinderEngine"] = {kEngine, obj};
        }
        const fs::path glb = benchDir() / "grid_1M.glb", obj = benchDir() / "grid_1M.obj";
        writeGridGlb(708, glb); // 1,002,528 triangles
        writeObj(loadGltf(glb), obj);
        f["grid_1M"] = {glb, obj};
        return f;
    }();
    return files;
}

void loadGltfCase(benchmark::State& state, const std::string& name) {
    const fs::path file = cases().at(name).first;
    size_t triangles = 0;
    for (auto _ : state) {
        const GltfModel m = loadGltf(file);
        triangles = 0;
        for (const GltfDraw& d : m.draws)
            triangles += m.meshes[d.mesh].triangleCount();
        benchmark::DoNotOptimize(triangles);
    }
    state.counters["triangles"] = double(triangles);
}

void loadObjCase(benchmark::State& state, const std::string& name) {
    const fs::path file = cases().at(name).second;
    size_t triangles = 0;
    for (auto _ : state) {
        const Mesh m = loadObj(file);
        triangles = m.triangleCount();
        benchmark::DoNotOptimize(triangles);
    }
    state.counters["triangles"] = double(triangles);
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    using namespace texel;
    benchmark::Initialize(&argc, argv);
    for (const auto& [name, files] : cases()) {
        benchmark::RegisterBenchmark(("gltf/" + name).c_str(), loadGltfCase, name)
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
        benchmark::RegisterBenchmark(("obj/" + name).c_str(), loadObjCase, name)
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
    }
    registerGltfDrawBenchmarks();
    benchmark::RunSpecifiedBenchmarks();
    printGltfDrawRatios();
    benchmark::Shutdown();
    return 0;
}
