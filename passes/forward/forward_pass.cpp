#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"

#include <string>

namespace texel {
namespace {

std::string nameOf(const ForwardPass::Variant& v) {
    std::string name = "forward " + v.material.name();
    if (!v.frame.shadows) name += " unshadowed";
    return name;
}

} // namespace

ForwardPass::ForwardPass(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), materialSamplers_(ctx, samplers), solidSampler_(samplers.get(SamplerDesc{})) {}

ForwardPass::Variant ForwardPass::variantOf(const Material& m, const FrameVariant& frame) {
    return {MaterialKey::of(m, frame.uber), frame};
}

Pipeline ForwardPass::createPipeline(const Variant& v) const {
    // Open surfaces (a plane, an OBJ with holes) are seen from both sides; the shader flips
    // the normal of back faces.
    GraphicsPipelineDesc desc =
        surfacePipelineDesc(nameOf(v),
                            {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                             {spirvOf(spv_forward_mesh_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
                            materialDescriptorBindings(), sizeof(DrawConstants), v.frame);
    v.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void ForwardPass::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                          const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        const Material& m = scene.draws()[i].instance->material;
        const Variant v = variantOf(m, variant);
        try {
            resolved_.set(i, {&pipelines_.prepare(v, [&] { return createPipeline(v); }),
                              materialSamplers_.of(m)});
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
        d.setConstants(scene.draws()[i].constants);
        d.bindings = materialBindings(frame.scene.draws[i], s.sampler, solidSampler_);
    }
    addSurfacePass(graph, frame, scene, "forward", std::move(list));
}

} // namespace texel
