#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/surface_pass.h"
#include "passes/frame/surface_draws.h"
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
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        const DrawResources& r = frame.scene.draws[i];
        const Material& m = draw.instance->material;
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = &pipelines_.at(variantOf(m, frame.variant), "forward");
        d.setConstants(draw.constants);
        d.bindings = {SurfaceBinding::sampled(1, r.texture, samplerFor(m)),
                      SurfaceBinding::uniform(2, r.mapping, sizeof(MappingUniforms)),
                      SurfaceBinding::storage(3, r.satTable),
                      SurfaceBinding::storage(4, r.satMean, 16)};
    }
    addSurfacePass(graph, frame, scene, "forward", std::move(list));
}

} // namespace texel
