// texel-bench-gltf's GPU half (issue 23): draws per frame and frame time against primitive count.
// One 128 x 128 quad grid (32,768 triangles) written as a .glb of P x P primitives of one mesh
// (P = 1, 4, 16, 64: 1 to 4,096 draws of the same triangles, each primitive its own vertices),
// rendered by the forward technique at 256 x 256 with one unshadowed light: the grid seen whole
// ("visible"), and the same scene with the camera turned away ("culled": every triangle is
// clipped, so what is left is the per-draw cost: push constants, push descriptors, the draw and
// its vertex work), the floor of a draw on lavapipe. Per-draw cost = (t_N - t_1) / (N - 1).
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tools/bench/bench_util.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

namespace texel {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kGrid = 128; // quads a side
const uint32_t kSplits[] = {1, 4, 16, 64};

template <class T> void put(std::string& b, const T& v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// The grid over [0, 1]^2 in the x-z plane as `split` x `split` primitives of one mesh, each a
// patch with its own positions, normals, uvs and u32 indices.
void writeSplitGrid(uint32_t split, const fs::path& path) {
    const uint32_t side = kGrid / split, verts = (side + 1) * (side + 1);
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
                    put(bin, float(pi * side + i) / kGrid);
                    put(bin, 0.0f);
                    put(bin, float(pj * side + j) / kGrid);
                }
            const size_t n = bin.size();
            for (uint32_t k = 0; k < verts; ++k) {
                put(bin, 0.0f);
                put(bin, 1.0f);
                put(bin, 0.0f);
            }
            const size_t t = bin.size();
            for (uint32_t j = 0; j <= side; ++j)
                for (uint32_t i = 0; i <= side; ++i) {
                    put(bin, float(pi * side + i) / kGrid);
                    put(bin, float(pj * side + j) / kGrid);
                }
            const size_t x = bin.size();
            for (uint32_t j = 0; j < side; ++j)
                for (uint32_t i = 0; i < side; ++i) {
                    const uint32_t a = j * (side + 1) + i, b = a + 1, c = a + side + 1, d = c + 1;
                    for (uint32_t v : {a, c, b, b, c, d})
                        put(bin, v);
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

fs::path gridFile(uint32_t split) {
    const fs::path dir = fs::temp_directory_path() / "texel_gltf_bench";
    fs::create_directories(dir);
    const fs::path path = dir / ("grid_split_" + std::to_string(split) + ".glb");
    if (!fs::exists(path)) writeSplitGrid(split, path);
    return path;
}

Scene gridScene(uint32_t split, bool culled) {
    // The grid scaled to 4 x 4 about the origin, seen from above at 45 degrees; culled: the
    // camera looks up and away, so no triangle survives clipping.
    const std::string target = culled ? "[0.0, 8.0, 10.0]" : "[0.0, 0.0, 0.0]";
    return loadSceneText(R"([camera]
position = [0.0, 3.5, 3.5]
target = )" + target + R"(
fov = 60
[[light]]
type = "directional"
direction = [-0.3, -1.0, -0.2]
[[mesh]]
file = ")" + gridFile(split).string() +
                             R"("
translate = [-2.0, 0.0, -2.0]
scale = [4.0, 1.0, 4.0]
[mesh.material]
texture = "checker"
[output]
width = 256
height = 256
)",
                         "gltf draws", fs::temp_directory_path());
}

std::string key(uint32_t split, bool culled, const char* what) {
    return std::string(culled ? "culled" : "visible") + "/" + std::to_string(split * split) + "/" +
           what;
}

void drawCase(benchmark::State& state, uint32_t split, bool culled) {
    bench::Device& d = bench::device();
    const Scene scene = gridScene(split, culled);
    FrameRenderer renderer(d.ctx, d.allocator, scene);
    RenderRequest request;
    request.timings = true;
    renderer.render(request); // warm: transients created, pipelines' first use
    for (auto _ : state) {
        double gpu = 0;
        const double wall =
            bench::cpuMs([&] { gpu = bench::totalMs(renderer.render(request).timings); });
        bench::record(state, key(split, culled, "gpu"), gpu);
        bench::samples()[key(split, culled, "wall")].push_back(wall);
    }
    state.counters["draws"] = double(renderer.gpuScene().draws().size());
}

} // namespace

void registerGltfDrawBenchmarks() {
    for (bool culled : {false, true})
        for (uint32_t split : kSplits)
            benchmark::RegisterBenchmark(("draws/" + std::string(culled ? "culled/" : "visible/") +
                                          std::to_string(split * split))
                                             .c_str(),
                                         drawCase, split, culled)
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond)
                ->MinTime(1.0);
}

// The medians of this run as one table: frame time against draws, and the per-draw cost of
// splitting (visible) next to the floor (culled).
void printGltfDrawRatios() {
    if (bench::samples().empty()) return;
    std::printf("\nglTF draws: %u triangles as N primitives, 256x256, forward (medians of this "
                "run)\n",
                2 * kGrid * kGrid);
    std::printf("%8s %14s %14s %14s %14s %16s %16s\n", "draws", "visible GPU", "visible wall",
                "culled GPU", "culled wall", "us/draw visible", "us/draw culled");
    const double v1 = bench::median(key(1, false, "gpu")), c1 = bench::median(key(1, true, "gpu"));
    for (uint32_t split : kSplits) {
        const double n = double(split) * split;
        const double v = bench::median(key(split, false, "gpu")),
                     c = bench::median(key(split, true, "gpu"));
        const double vw = bench::median(key(split, false, "wall")),
                     cw = bench::median(key(split, true, "wall"));
        if (n == 1)
            std::printf("%8.0f %11.3f ms %11.3f ms %11.3f ms %11.3f ms %16s %16s\n", n, v, vw, c,
                        cw, "-", "-");
        else
            std::printf("%8.0f %11.3f ms %11.3f ms %11.3f ms %11.3f ms %16.2f %16.2f\n", n, v, vw,
                        c, cw, (v - v1) / (n - 1) * 1e3, (c - c1) / (n - 1) * 1e3);
    }
    std::printf("4096 draws / 1 draw of the same triangles: %.2fx GPU time (visible), %.2fx "
                "(culled)\n",
                bench::median(key(64, false, "gpu")) / v1,
                bench::median(key(64, true, "gpu")) / c1);
}

} // namespace texel
