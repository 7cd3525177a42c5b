#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"

#include <glm/matrix.hpp>

#include <string>

namespace texel {
namespace {

std::string nameOf(const ForwardPass::Variant& v) {
    std::string name = "forward " + v.material.name();
    if (!v.frame.shadows) name += " unshadowed";
    const ForwardMaterial::Key& f = v.forward;
    if (f.alpha == ForwardMaterial::Alpha::Mask) name += " mask";
    if (f.alpha == ForwardMaterial::Alpha::Blend) name += " blend";
    if (!f.doubleSided) name += " culled";
    if (v.mirrored) name += " mirrored";
    if (f.occlusionMap) name += " occlusion";
    if (f.emissiveMap) name += " emissive";
    return name;
}

// mesh.frag.glsl's own constants (below the material module's 40).
constexpr uint32_t kAlphaModeId = 0, kAlphaCutoffId = 1, kOcclusionMapId = 2, kEmissiveMapId = 3,
                   kMirroredId = 4, kGreyEmissionId = 5;
constexpr uint32_t kOcclusionBinding = 6, kEmissiveBinding = 7;

// DrawConstants, then mesh.frag's TEXEL_DRAW_TECHNIQUE_VEC4: emissive rgb, occlusion strength.
struct ForwardConstants {
    DrawConstants draw;
    glm::vec4 emissionAndOcclusion;
};
static_assert(sizeof(ForwardConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

} // namespace

ForwardPass::ForwardPass(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), materialSamplers_(ctx, samplers), solidSampler_(samplers.get(SamplerDesc{})) {}

ForwardPass::Variant ForwardPass::variantOf(const Material& m, const FrameVariant& frame,
                                            bool mirrored) {
    const ForwardMaterial::Key forward = ForwardMaterial::of(m).key;
    return {MaterialKey::of(m, frame.uber), frame, forward, mirrored};
}

std::vector<DescriptorBinding> ForwardPass::forwardBindings() {
    std::vector<DescriptorBinding> b = materialDescriptorBindings();
    for (uint32_t binding : {kOcclusionBinding, kEmissiveBinding})
        b.push_back(
            {binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    return b;
}

Pipeline ForwardPass::createPipeline(const Variant& v) const {
    // Open surfaces (a plane, an OBJ with holes) are seen from both sides by default
    // (double_sided), the shader flipping the normal of back faces; single-sided draws cull.
    GraphicsPipelineDesc desc =
        surfacePipelineDesc(nameOf(v),
                            {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                             {spirvOf(spv_forward_mesh_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
                            forwardBindings(), sizeof(ForwardConstants), v.frame);
    v.material.specialize(desc.specialization);
    const ForwardMaterial::Key& f = v.forward;
    desc.specialization.set(kAlphaModeId, int32_t(f.alpha));
    desc.specialization.set(kAlphaCutoffId, f.cutoff);
    desc.specialization.set(kOcclusionMapId, f.occlusionMap);
    desc.specialization.set(kEmissiveMapId, f.emissiveMap);
    desc.specialization.set(kMirroredId, v.mirrored);
    desc.specialization.set(kGreyEmissionId, f.greyEmission);
    // A mirrored draw's front faces wind clockwise in the view's terms: cull its front.
    if (!f.doubleSided) desc.cullMode = v.mirrored ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT;
    if (f.alpha == ForwardMaterial::Alpha::Blend) {
        // Over what is behind (drawn back to front by the frame's blended stage); a blended
        // surface hides nothing drawn after it.
        desc.alphaBlend = true;
        desc.depthWrite = false;
    }
    return createGraphicsPipeline(ctx_, desc);
}

void ForwardPass::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                          const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        const Material& m = scene.draws()[i].instance->material;
        const bool mirrored = glm::determinant(glm::mat3(scene.draws()[i].constants.model)) < 0;
        const Variant v = variantOf(m, variant, mirrored);
        try {
            const ForwardMaterial f = ForwardMaterial::of(m);
            auto mapSampler = [&](const char* param) {
                return m.params.isImage(param) ? materialSamplers_.forImage(m.params.choice(param))
                                               : solidSampler_;
            };
            resolved_.set(i, {&pipelines_.prepare(v, [&] { return createPipeline(v); }),
                              materialSamplers_.resolve(m, scene.draws()[i]),
                              mapSampler("occlusion_map"), mapSampler("emissive_map"), f});
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': technique 'forward': " + e.what());
        }
    }
}

void ForwardPass::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                         std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, "forward");
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.pipeline;
        ForwardConstants c{scene.draws()[i].constants,
                           glm::vec4(s.forward.emissive, s.forward.occlusionStrength)};
        c.draw.color.a = s.forward.opacity;
        d.setConstants(c);
        const DrawResources& r = frame.scene.draws[i];
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        // Without a map the binding holds the base texture (not read: the constant is off).
        d.bindings.push_back(SurfaceBinding::sampled(
            kOcclusionBinding, imageOrTexture(r, "occlusion_map"), s.occlusionSampler));
        d.bindings.push_back(SurfaceBinding::sampled(
            kEmissiveBinding, imageOrTexture(r, "emissive_map"), s.emissiveSampler));
    }
    // The opaque stage's draws and the blended stage's (back to front) come in separate calls.
    const bool blended =
        !list.empty() && forwardBlended(scene.draws()[list.front().index].instance->material);
    addSurfacePass(graph, frame, scene, blended ? "forward blended" : "forward", std::move(list));
}

} // namespace texel
