#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "engine/render/mesh_vertex_layout.h"
#include "passes/frame/mesh_draw.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"
#include "shaders/forward/mesh_reference.frag.h"
#include "shaders/forward/mesh_sat.frag.h"


namespace texel {

ForwardPass::ForwardPass(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), samplers_(samplers),
      maxAnisotropy_(ctx.features().samplerAnisotropy ? 16.0f : 1.0f) {
    pipelineFor(FilterVariant::Samplers); // the common one up front; the others on first use
}

int ForwardPass::variantOf(const Material& m) {
    const TextureFilter f = textureFilterOf(m.filter);
    return f == TextureFilter::Sat         ? FilterVariant::Sat
           : f == TextureFilter::Reference ? FilterVariant::Reference
                                           : FilterVariant::Samplers;
}

const Pipeline& ForwardPass::pipelineFor(int variant) const {
    if (pipelines_[variant]) return *pipelines_[variant];
    const std::span<const uint32_t> fragments[3] = {spirvOf(spv_forward_mesh_frag),
                                                    spirvOf(spv_forward_mesh_sat_frag),
                                                    spirvOf(spv_forward_mesh_reference_frag)};
    const char* names[3] = {"forward", "forward sat", "forward reference"};
    GraphicsPipelineDesc desc;
    desc.name = names[variant];
    desc.shaders = {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {fragments[variant], VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                     {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     shadowMapsBinding()};
    desc.pushConstantBytes = sizeof(DrawConstants);
    desc.vertices = meshVertexLayout();
    desc.colorFormats = {kHdrFormat};
    desc.depthFormat = kDepthFormat;
    // Open surfaces (a plane, an OBJ with holes) are seen from both sides; the shader flips
    // the normal of back faces.
    desc.cullMode = VK_CULL_MODE_NONE;
    pipelines_[variant] = std::make_unique<Pipeline>(createGraphicsPipeline(ctx_, desc));
    return *pipelines_[variant];
}

VkSampler ForwardPass::samplerFor(const Material& m) const {
    SamplerDesc s; // trilinear, repeat
    if (m.filter == "nearest") {
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter == "bilinear") {
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter == "anisotropic") {
        s.maxAnisotropy = maxAnisotropy_;
    } else if (m.filter == "reference") {
        // texelFetch of level 0 only; the sampler's state is not used.
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter != "trilinear" && m.filter != "sat") {
        throw InputError("material.filter '" + m.filter +
                         "' is not supported by the forward technique "
                         "(nearest, bilinear, trilinear, anisotropic, sat, reference)");
    }
    return samplers_.get(s);
}

void ForwardPass::prepare(const GpuScene& scene, std::span<const uint32_t> draws) const {
    for (uint32_t i : draws)
        pipelineFor(variantOf(scene.draws()[i].instance->material));
}

void ForwardPass::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                         std::span<const uint32_t> draws) const {
    struct Data {
        ImageHandle color, depth, shadowMaps;
        BufferHandle frame;
        std::vector<DrawResources> draws;
    };
    std::vector<VkSampler> samplers;
    std::vector<const Pipeline*> pipelines;
    for (uint32_t i : draws) {
        samplers.push_back(samplerFor(scene.draws()[i].instance->material));
        pipelines.push_back(&pipelineFor(variantOf(scene.draws()[i].instance->material)));
    }
    const Data& data = graph.addPass<Data>(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.color = b.colorAttachment(frame.hdr, frame.colorLoad());
            out.depth = b.depthAttachment(frame.depth, frame.depthLoad());
            out.frame = b.read(frame.uniforms, Access::UniformGraphics);
            out.shadowMaps = b.read(frame.shadowMaps, Access::SampledFragment);
            for (uint32_t i : draws) {
                const DrawResources& r = frame.scene.draws[i];
                readMesh(b, r);
                b.read(r.texture, Access::SampledFragment);
                b.read(r.mapping, Access::UniformGraphics);
                b.read(r.satTable, Access::StorageBufferReadGraphics);
                b.read(r.satMean, Access::StorageBufferReadGraphics);
                out.draws.push_back(r);
            }
        },
        [&scene, samplers, pipelines, shadowSampler = frame.shadowSampler,
         indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            VkDescriptorBufferInfo frameInfo{res.buffer(d.frame), 0, sizeof(FrameUniforms)};
            VkDescriptorImageInfo shadowInfo{shadowSampler, res.view(d.shadowMaps),
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            for (size_t k = 0; k < indices.size(); ++k) {
                const GpuDraw& draw = scene.draws()[indices[k]];
                const DrawResources& r = d.draws[k];
                VkDescriptorImageInfo tex{samplers[k], res.view(r.texture),
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorBufferInfo mappingInfo{res.buffer(r.mapping), 0,
                                                   sizeof(MappingUniforms)};
                VkDescriptorBufferInfo satInfo{res.buffer(r.satTable), 0, VK_WHOLE_SIZE};
                VkDescriptorBufferInfo meanInfo{res.buffer(r.satMean), 0, 16};
                VkWriteDescriptorSet writes[] = {
                    bufferWrite(0, &frameInfo),
                    imageWrite(1, &tex),
                    bufferWrite(2, &mappingInfo),
                    bufferWrite(3, &satInfo, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    bufferWrite(4, &meanInfo, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    imageWrite(kShadowMapsBinding, &shadowInfo)};
                const Pipeline& pipeline = *pipelines[k];
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, draw.constants);
                drawMesh(cmd, res, r, draw);
            }
        });
    frame.hdr = data.color;
    frame.depth = data.depth;
}

} // namespace texel
