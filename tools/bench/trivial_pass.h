#pragma once
// The benchmarks' floor (frame_bench, envmap_bench): one full-screen triangle writing a constant
// colour, blended so llvmpipe cannot skip the shading (LAVAPIPE.md: opaque overdraw is dropped
// per tile), timed by its GPU timestamps. `frame(false)` is the same pass without its draw (its
// clear alone), so the draw's own cost is the difference.
#include "engine/graph/transient_cache.h"
#include "engine/render/pipeline.h"
#include "frame_cases.h"
#include "shaders/bench/constant.frag.h"
#include "shaders/tonemap/fullscreen.vert.h"

#include <memory>

namespace texel::bench {

class TrivialPass {
  public:
    TrivialPass(uint32_t w, uint32_t h)
        : target_{ImageKind::Image2D, VK_FORMAT_R8G8B8A8_SRGB, w, h} {
        GraphicsPipelineDesc desc;
        desc.name = "constant";
        desc.shaders = {{spirvOf(spv_tonemap_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_bench_constant_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.colorFormats = {VK_FORMAT_R8G8B8A8_SRGB};
        desc.cullMode = VK_CULL_MODE_NONE;
        desc.alphaBlend = true;
        pipeline_ = createGraphicsPipeline(device().ctx, desc);
    }
    double frame(bool draw = true) {
        RenderGraph graph;
        graph.useTransientCache(cache_);
        ImageHandle image = graph.createImage("constant target", target_);
        struct Data {
            ImageHandle out;
        };
        const Data& data = graph.addPass<Data>(
            "constant", PassKind::Graphics,
            [&](PassBuilder& b, Data& out) {
                out.out = b.colorAttachment(image, AttachmentLoad::clearColor(0, 0, 0, 1));
            },
            [&](const PassResources&, const Data&, VkCommandBuffer cmd) {
                if (!draw) return;
                pipeline_.bind(cmd);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            });
        graph.exportImage(data.out, Access::SampledFragment);
        RunOptions options;
        options.timings = true;
        return gpuMs(graph.run(device().ctx, device().allocator, options));
    }

  private:
    ImageDesc target_;
    Pipeline pipeline_;
    std::shared_ptr<TransientCache> cache_ = std::make_shared<TransientCache>();
};

} // namespace texel::bench
