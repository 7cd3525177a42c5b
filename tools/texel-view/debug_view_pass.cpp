#include "tools/texel-view/debug_view_pass.h"

#include "shaders/overlay/debug_view.frag.h"
#include "shaders/tonemap/fullscreen.vert.h"

namespace texel {

const std::vector<std::string>& debugViewNames() {
    static const std::vector<std::string> names = {"final", "hdr", "depth"};
    return names;
}

DebugViewPass::DebugViewPass(Context& ctx, SamplerCache& samplers, VkFormat displayFormat) {
    for (int view = 0; view < 2; ++view) {
        GraphicsPipelineDesc desc;
        desc.name = view == 0 ? "debug view hdr" : "debug view depth";
        desc.shaders = {{spirvOf(spv_tonemap_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_overlay_debug_view_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.bindings = {
            {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.pushConstantBytes = 8;
        desc.specialization.set(0, int32_t(view));
        desc.colorFormats = {displayFormat};
        desc.depthTest = desc.depthWrite = false;
        desc.cullMode = VK_CULL_MODE_NONE;
        pipelines_[size_t(view)] = createGraphicsPipeline(ctx, desc);
    }
    SamplerDesc s;
    s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = samplers.get(s);
}

ImageHandle DebugViewPass::record(RenderGraph& graph, DebugView view, ImageHandle display,
                                  ImageHandle hdr, ImageHandle depth, const Camera& camera) const {
    // A frame drawn straight into the display (FrameRendererOptions::directDisplay) has no HDR
    // image: its "hdr" is the final picture.
    if (view == DebugView::Final || (view == DebugView::Hdr && !hdr.valid())) return display;
    struct Data {
        ImageHandle source, out;
    };
    const Pipeline& pipeline = pipelines_[view == DebugView::Hdr ? 0 : 1];
    const struct Params {
        float near, far;
    } params{camera.near, camera.far};
    const Data& data = graph.addPass<Data>(
        view == DebugView::Hdr ? "debug view: hdr" : "debug view: depth", PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.source = b.read(view == DebugView::Hdr ? hdr : depth, Access::SampledFragment);
            d.out = b.colorAttachment(display, AttachmentLoad::dontCare());
        },
        [this, &pipeline, params](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            pipeline.bind(cmd);
            VkDescriptorImageInfo info{sampler_, res.view(d.source),
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet writes[] = {imageWrite(0, &info)};
            pipeline.push(cmd, writes);
            pipeline.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    return data.out;
}

} // namespace texel
