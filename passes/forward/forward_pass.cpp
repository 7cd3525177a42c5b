#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/surface_pass.h"
#include "passes/frame/mesh_draw.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"

#include <string>

namespace texel {
namespace {

// shaders/forward/mesh.frag.glsl's constant_id values.
enum SpecId : uint32_t { kUber = 0, kMapping, kInverse, kSeam, kFunction, kFilter };

std::string nameOf(const ForwardPass::Variant& v) {
    std::string name = "forward";
    if (v.frame.uber) name += " uber";
    name += " map" + std::to_string(v.mapping) + " inv" + std::to_string(v.inverse) + " seam" +
            std::to_string(v.seam) + " fn" + std::to_string(v.function) + " filter" +
            std::to_string(v.filter);
    if (!v.frame.shadows) name += " unshadowed";
    return name;
}

} // namespace

ForwardPass::ForwardPass(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), samplers_(samplers),
      maxAnisotropy_(ctx.features().samplerAnisotropy ? 16.0f : 1.0f) {}

ForwardPass::Variant ForwardPass::variantOf(const Material& m, const FrameVariant& frame) {
    const TextureFilter filter = textureFilterOf(m.filter);
    const FunctionTexture fn = functionTextureOf(m.texture);
    Variant v;
    v.frame = frame;
    if (frame.uber) {
        // One pipeline per filter family, the rest read from MappingUniforms at run time.
        v.filter = int(filter == TextureFilter::Sat || filter == TextureFilter::Reference
                           ? filter
                           : TextureFilter::Trilinear);
        return v;
    }
    v.mapping = int(m.mapping);
    // The inverse matters for the cylinder and sphere only; the seam for every projection
    // (uv mapping uses implicit derivatives whatever it says).
    if (m.mapping == Mapping::Cylindrical || m.mapping == Mapping::Spherical)
        v.inverse = int(m.inverse);
    if (m.mapping != Mapping::UV) v.seam = int(m.seam);
    v.function = int(fn);
    v.filter = int(filter);
    if (fn == FunctionTexture::Image) {
        // The sampler does the filtering: the four sampler filters run the same shader code.
        if (filter != TextureFilter::Sat && filter != TextureFilter::Reference)
            v.filter = int(TextureFilter::Trilinear);
    } else {
        // Functions: nearest = bilinear (a point sample), sat = trilinear (the analytic box).
        if (filter == TextureFilter::Bilinear) v.filter = int(TextureFilter::Nearest);
        if (filter == TextureFilter::Sat) v.filter = int(TextureFilter::Trilinear);
    }
    return v;
}

Pipeline ForwardPass::createPipeline(const Variant& v) const {
    // Open surfaces (a plane, an OBJ with holes) are seen from both sides; the shader flips
    // the normal of back faces.
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        nameOf(v),
        {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_forward_mesh_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
         {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
         {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
         {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}},
        sizeof(DrawConstants), v.frame);
    desc.specialization.set(kUber, v.frame.uber);
    desc.specialization.set(kMapping, int32_t(v.mapping));
    desc.specialization.set(kInverse, int32_t(v.inverse));
    desc.specialization.set(kSeam, int32_t(v.seam));
    desc.specialization.set(kFunction, int32_t(v.function));
    desc.specialization.set(kFilter, int32_t(v.filter));
    return createGraphicsPipeline(ctx_, desc);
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

void ForwardPass::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                          const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        const Variant v = variantOf(scene.draws()[i].instance->material, variant);
        pipelines_.prepare(v, [&] { return createPipeline(v); });
    }
}

void ForwardPass::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                         std::span<const uint32_t> draws) const {
    struct Data {
        SurfaceTargets targets;
        std::vector<DrawResources> draws;
    };
    std::vector<VkSampler> samplers;
    std::vector<const Pipeline*> pipelines;
    for (uint32_t i : draws) {
        samplers.push_back(samplerFor(scene.draws()[i].instance->material));
        pipelines.push_back(
            &pipelines_.at(variantOf(scene.draws()[i].instance->material, frame.variant),
                           "forward"));
    }
    const Data& data = graph.addPass<Data>(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.targets = SurfaceTargets::declare(b, frame);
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
        [&scene, samplers, pipelines,
         indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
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
                    frameSet.uniformsWrite(),
                    imageWrite(1, &tex),
                    bufferWrite(2, &mappingInfo),
                    bufferWrite(3, &satInfo, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    bufferWrite(4, &meanInfo, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    frameSet.shadowMapsWrite()};
                const Pipeline& pipeline = *pipelines[k];
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, draw.constants);
                drawMesh(cmd, res, r, draw);
            }
        });
    data.targets.storeInto(frame);
}

} // namespace texel
