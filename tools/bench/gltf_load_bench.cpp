// glTF load time against the OBJ path on the same geometry (issue 23's performance part, CPU
// side only): 2CylinderEngine.glb (Debian's assimp-testmodels) and a 1M-triangle grid .glb (one
// primitive, gltf_grid.h), each also written as an OBJ of the same world-space triangles,
// positions, normals and uvs (both loaders then make tangents from the uvs). The GPU half (frame
// time against primitive count) is gltf_draw_bench.cpp.
#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/obj_loader.h"
#include "tools/bench/gltf_grid.h"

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
        bench::writeGridGlb(708, 1, glb); // 1,002,528 triangles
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
