#include "passes/tonemap/tonemap_pass.h"

#include "engine/core/error.h"
#include "shaders/tonemap/fullscreen.vert.h"
#include "shaders/tonemap/tonemap.frag.h"

namespace texel {

ToneMap toneMapFromName(const std::string& name) {
    if (name == "clamp") return ToneMap::Clamp;
    if (name == "reinhard") return ToneMap::Reinhard;
    if (name == "aces") return ToneMap::Aces;
    throw InputError("output.tonemap '" + name + "' is unknown (clamp, reinhard, aces)");
}

TonemapPass::TonemapPass(Context& ctx, SamplerCache& samplers, VkFormat outputFormat)
    : format_(outputFormat) {
    GraphicsPipelineDesc desc;
    desc.name = "tonemap";
    desc.shaders = {{spirvOf(spv_tonemap_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {spirvOf(spv_tonemap_tonemap_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.pushConstantBytes = 8;
    desc.colorFormats = {outputFormat};
    desc.cullMode = VK_CULL_MODE_NONE;
    pipeline_ = createGraphicsPipeline(ctx, desc);
    SamplerDesc s;
    s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = samplers.get(s);
}

ImageHandle TonemapPass::record(RenderGraph& graph, ImageHandle hdr, float exposure, ToneMap mode,
                                ImageHandle target, std::optional<VkRect2D> scissor) const {
    struct Data {
        ImageHandle hdr, out;
    };
    if (!target.valid()) {
        const ImageDesc& src = graph.imageDesc(hdr);
        target = graph.createImage("display",
                                   ImageDesc{ImageKind::Image2D, format_, src.width, src.height});
    }
    struct Params {
        float exposure;
        int mode;
    } params{exposure, int(mode)};
    const Data& data = graph.addPass<Data>(
        "tonemap", PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.hdr = b.read(hdr, Access::SampledFragment);
            d.out = b.colorAttachment(target, AttachmentLoad::dontCare());
            if (scissor) b.scissor(*scissor);
        },
        [this, params](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            pipeline_.bind(cmd);
            VkDescriptorImageInfo info{sampler_, res.view(d.hdr),
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet writes[] = {imageWrite(0, &info)};
            pipeline_.push(cmd, writes);
            pipeline_.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    return data.out;
}

} // namespace texel
