#pragma once
// Shared by the frame benchmarks (frame_bench, technique_bench): whole frames of a
// FrameRenderer timed by the sum of their GPU timestamps (on lavapipe only a command buffer's
// total is right for graphics work), rendered as cases in turn so that load from other
// processes hits every case of a benchmark alike.
#include "bench_util.h"
#include "passes/frame/frame_renderer.h"

#include <functional>
#include <memory>

namespace texel::bench {

inline double gpuMs(const std::vector<PassTiming>& timings) {
    double sum = 0;
    for (const PassTiming& t : timings)
        sum += t.ms;
    return sum;
}

// One case of a benchmark: renders a frame, returns its GPU ms.
struct Case {
    std::string key;
    std::function<double()> frame;
};

// Every iteration renders each case once, in turn (after one warm-up frame each).
inline void runCases(benchmark::State& state, std::vector<Case>& cases) {
    for (Case& c : cases)
        c.frame();
    for (auto _ : state) {
        double total = 0;
        for (Case& c : cases) {
            const double ms = c.frame();
            samples()[c.key].push_back(ms);
            total += ms;
        }
        state.SetIterationTime(total / 1000.0);
    }
}

// `direct`: FrameRendererOptions::directDisplay, texel-render's path for a PNG.
inline std::unique_ptr<FrameRenderer> renderer(const Scene& scene, bool uber = false,
                                               bool direct = false) {
    FrameRendererOptions options;
    options.uberShaders = uber;
    options.directDisplay = direct;
    return std::make_unique<FrameRenderer>(device().ctx, device().allocator, scene, kDisplayFormat,
                                           options);
}

inline double timedFrame(FrameRenderer& r) {
    RenderRequest request;
    request.timings = true;
    return gpuMs(r.render(request).timings);
}

} // namespace texel::bench
