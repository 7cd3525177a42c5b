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
#include "tools/bench/gltf_grid.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace texel {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kGrid = 128; // quads a side
const uint32_t kSplits[] = {1, 4, 16, 64};

fs::path gridFile(uint32_t split) {
    const fs::path dir = fs::temp_directory_path() / "texel_gltf_bench";
    fs::create_directories(dir);
    const fs::path path = dir / ("grid_split_" + std::to_string(split) + ".glb");
    if (!fs::exists(path)) bench::writeGridGlb(kGrid, split, path);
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
