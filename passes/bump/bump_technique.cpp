#include "passes/bump/bump_technique.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "passes/height/height_field.h"
#include "shaders/bump/bump.frag.h"
#include "shaders/bump/bump.vert.h"

namespace texel {
namespace {

const std::vector<std::string> kViews = {"lit", "normals"};

} // namespace

std::vector<ParamDecl> bumpParams() {
    std::vector<ParamDecl> params = bumpHeightParams();
    params.push_back(choiceParam("bump_view", kViews,
                                 "lit: the base texture lit with the perturbed normal; normals: "
                                 "that world-space normal as a colour (n * 0.5 + 0.5)"));
    return params;
}

BumpTechnique::BumpTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers) {}

BumpTechnique::Key BumpTechnique::keyOf(const MeshInstance& mesh, const FrameVariant& variant) {
    const Material& m = mesh.material;
    return {bumpSurfaceKeyOf(mesh), m.params.choiceIndex("bump_view", kViews), MaterialKey::of(m),
            variant};
}

Pipeline BumpTechnique::createPipeline(const Key& key, const std::string& heightName) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    for (const DescriptorBinding& b : bumpSurfaceDescriptorBindings())
        bindings.push_back(b);
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "bump " + heightName + " " + kViews[key.view] + " " + key.material.name(),
        {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_bump_bump_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        bindings, sizeof(BumpConstants), key.frame);
    specializeBumpSurface(desc.specialization, key.surface);
    desc.specialization.set(3, int32_t(key.view));
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void BumpTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                            const FrameVariant& variant) const {
    // Draw i is mesh i of the scene: name it in the message.
    for (uint32_t i : draws) {
        try {
            checkBumpDraw(scene, i, "bump");
            const MeshInstance& mesh = *scene.draws()[i].instance;
            const TechniqueParams& p = mesh.material.params;
            const Key key = keyOf(mesh, variant);
            Resolved r;
            r.pipeline = &pipelines_.prepare(
                key, [&] { return createPipeline(key, heightFieldName(mesh.material)); });
            r.material = materialSamplers_.resolve(mesh.material, scene.draws()[i]);
            r.height =
                glm::vec4(float(p.number("height_scale")), float(p.number("height_bias")), 0, 0);
            resolved_.set(i, r);
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void BumpTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                           std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, "bump");
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.pipeline;
        d.setConstants(BumpConstants{scene.draws()[i].constants, s.height});
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        appendBumpSurfaceBindings(d.bindings, r, sampler_);
    }
    addSurfacePass(graph, frame, scene, "bump", std::move(list));
}

} // namespace texel
