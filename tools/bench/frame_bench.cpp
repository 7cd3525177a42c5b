// texel-bench-frame: GPU time of a whole frame of a scene against a trivial full-screen pass
// of the same size, measured in one run (the ratio is the result; machines here are noisy).
//
// Time is the sum of the graph's GPU timestamps over the frame's command buffer. On lavapipe
// only a command buffer's total is right for graphics work (LAVAPIPE.md), so per-pass numbers
// are not used here.
#include "engine/graph/transient_cache.h"
#include "engine/render/pipeline.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "shaders/bench/constant.frag.h"
#include "shaders/tonemap/fullscreen.vert.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace texel {
namespace {

struct Device {
    Context ctx;
    Allocator allocator{ctx};
};

Device& device() {
    static Device d;
    return d;
}

double totalMs(const std::vector<PassTiming>& timings) {
    double sum = 0;
    for (const PassTiming& t : timings)
        sum += t.ms;
    return sum;
}

void BM_DefaultSceneFrame(benchmark::State& state) {
    Scene scene = loadScene("default", {"output.width=" + std::to_string(state.range(0)),
                                        "output.height=" + std::to_string(state.range(1))});
    FrameRenderer renderer(device().ctx, device().allocator, scene);
    renderer.render(); // warm-up: pipelines, transients
    RenderRequest request;
    request.timings = true;
    for (auto _ : state)
        state.SetIterationTime(totalMs(renderer.render(request).timings) / 1000.0);
}

// Baseline: one full-screen triangle writing a constant colour, blended so llvmpipe cannot
// skip the shading (LAVAPIPE.md: opaque overdraw is dropped per tile).
void BM_TrivialFullscreenPass(benchmark::State& state) {
    Device& d = device();
    GraphicsPipelineDesc desc;
    desc.name = "constant";
    desc.shaders = {{spirvOf(spv_tonemap_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {spirvOf(spv_bench_constant_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.colorFormats = {VK_FORMAT_R8G8B8A8_SRGB};
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.alphaBlend = true;
    Pipeline pipeline = createGraphicsPipeline(d.ctx, desc);
    const ImageDesc target{ImageKind::Image2D, VK_FORMAT_R8G8B8A8_SRGB, uint32_t(state.range(0)),
                           uint32_t(state.range(1))};
    auto cache = std::make_shared<TransientCache>();
    auto frame = [&](bool timed) {
        RenderGraph graph;
        graph.useTransientCache(cache);
        ImageHandle image = graph.createImage("constant target", target);
        struct Data {
            ImageHandle out;
        };
        const Data& data = graph.addPass<Data>(
            "constant", PassKind::Graphics,
            [&](PassBuilder& b, Data& out) {
                out.out = b.colorAttachment(image, AttachmentLoad::clearColor(0, 0, 0, 1));
            },
            [&](const PassResources&, const Data&, VkCommandBuffer cmd) {
                pipeline.bind(cmd);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            });
        graph.exportImage(data.out, Access::SampledFragment);
        RunOptions options;
        options.timings = timed;
        return totalMs(graph.run(d.ctx, d.allocator, options));
    };
    frame(false);
    for (auto _ : state)
        state.SetIterationTime(frame(true) / 1000.0);
}

BENCHMARK(BM_TrivialFullscreenPass)
    ->Args({1280, 720})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultSceneFrame)->Args({1280, 720})->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace
} // namespace texel

BENCHMARK_MAIN();
