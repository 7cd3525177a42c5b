// texel-bench-filter: GPU time of a frame of the built-in `filter-plane` scene at 1280x720 for
// each material.filter, as a ratio to trilinear measured in the same run.
//
// Time is the sum of the graph's GPU timestamps over the frame (forward pass, tonemap, copy of
// the display image): on lavapipe only a command buffer's total is right for graphics work
// (LAVAPIPE.md), so the forward pass is not timed on its own. The first frame (pipeline compile
// by llvmpipe, the SAT generation of `sat`) is a warm-up and not counted.
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tools/bench/bench_util.h"

#include <cstdio>
#include <string>
#include <vector>

namespace texel {
namespace {

const std::vector<std::string> kFilters{"nearest",     "bilinear", "trilinear",
                                        "anisotropic", "sat",      "reference"};

void BM_FilterFrame(benchmark::State& state) {
    const std::string filter = kFilters[size_t(state.range(0))];
    state.SetLabel(filter);
    Scene scene = loadScene(
        "filter-plane", {"output.width=1280", "output.height=720", "material.filter=" + filter});
    bench::Device& d = bench::device();
    FrameRenderer renderer(d.ctx, d.allocator, scene);
    renderer.render(); // warm-up
    RenderRequest request;
    request.timings = true;
    for (auto _ : state)
        bench::record(state, filter, bench::totalMs(renderer.render(request).timings));
}

BENCHMARK(BM_FilterFrame)
    ->DenseRange(0, 4)
    ->Iterations(10)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilterFrame)->Arg(5)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    const double trilinear = texel::bench::median("trilinear");
    std::printf("\nfilter-plane 1280x720, whole frame (forward + tonemap + copy), median GPU ms "
                "and ratio to trilinear:\n");
    std::printf("| filter | median ms | ratio |\n|---|---|---|\n");
    for (const std::string& f : texel::kFilters) {
        const double ms = texel::bench::median(f);
        if (ms > 0)
            std::printf("| %s | %.2f | %.2fx |\n", f.c_str(), ms,
                        trilinear > 0 ? ms / trilinear : 0.0);
    }
    benchmark::Shutdown();
    return 0;
}
