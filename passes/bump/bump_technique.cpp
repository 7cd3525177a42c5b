#include "passes/bump/bump_technique.h"

#include "engine/core/error.h"
#include "engine/mesh/teapot.h"
#include "engine/render/builtin_textures.h"
#include "engine/scene/solid_texture.h"
#include "passes/frame/parametric_surface.h"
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
    std::vector<ParamDecl> params = heightFieldParams();
    // Procedural bump: the material's solid texture as the height (height_field.h).
    params[0].choices.push_back(kSolidHeight);
    params[0].doc += "; or solid: the material's solid texture (noise, fbm, turbulence, sines) at "
                     "the object point, with its analytic gradient (procedural bump)";
    params.push_back(choiceParam("bump_view", kViews,
                                 "lit: the base texture lit with the perturbed normal; normals: "
                                 "that world-space normal as a colour (n * 0.5 + 0.5)"));
    return params;
}

void checkBumpMesh(const MeshInstance& mesh) {
    const Material& m = mesh.material;
    if (m.params.isImage("height") || m.params.choice("height") != kSolidHeight) return;
    const SolidTexture kind = solidTextureOf(m.texture);
    if (kind != SolidTexture::Noise && kind != SolidTexture::Fbm &&
        kind != SolidTexture::Turbulence && kind != SolidTexture::Sines)
        throw InputError("material.height 'solid' is the material's solid texture: "
                         "material.texture must be noise, fbm, turbulence or sines, got '" +
                         m.texture + "'");
    if (isSolidAtUv(m) || isBakedSolid(m))
        throw InputError("material.height 'solid' needs solid_space 'object' and solid_eval "
                         "'analytic' (its gradient is the noise's own)");
}

BumpTechnique::BumpTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers) {}

BumpTechnique::Key BumpTechnique::keyOf(const MeshInstance& mesh, const FrameVariant& variant) {
    const Material& m = mesh.material;
    return {int(parametricSurfaceOf(mesh, true)), heightFieldKind(m),
            m.params.choiceIndex("bump_view", kViews), MaterialKey::of(m), variant};
}

Pipeline BumpTechnique::createPipeline(const Key& key, const std::string& heightName) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    bindings.push_back(
        {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    bindings.push_back({7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT});
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "bump " + heightName + " " + kViews[key.view] + " " + key.material.name(),
        {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_bump_bump_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        bindings, sizeof(BumpConstants), key.frame);
    desc.specialization.set(0, int32_t(key.surface));
    desc.specialization.set(1, int32_t(key.height));
    desc.specialization.set(3, int32_t(key.view));
    desc.specialization.set(4, int32_t((kTeapotSegments + 1) * (kTeapotSegments + 1)));
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void BumpTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                            const FrameVariant& variant) const {
    // Draw i is mesh i of the scene: name it in the message.
    for (uint32_t i : draws) {
        try {
            if (!scene.draws()[i].mesh->hasUVs)
                throw InputError("technique 'bump' needs the mesh's uv (Pu, Pv): this OBJ has "
                                 "no texture coordinates");
            const MeshInstance& mesh = *scene.draws()[i].instance;
            const TechniqueParams& p = mesh.material.params;
            const Key key = keyOf(mesh, variant);
            Resolved r;
            r.pipeline = &pipelines_.prepare(
                key, [&] { return createPipeline(key, heightFieldName(mesh.material)); });
            r.baseSampler = materialSamplers_.of(mesh.material);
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
        // A function height field reads no image: the base texture stands in. Binding 7: the
        // teapot's patches; for other meshes (which read none) the SAT placeholder, a zero
        // storage buffer.
        d.bindings = materialBindings(r, s.baseSampler, sampler_);
        d.bindings.push_back(SurfaceBinding::sampled(6, imageOrTexture(r, "height"), sampler_));
        d.bindings.push_back(
            SurfaceBinding::storage(7, r.patches.valid() ? r.patches : r.satTable));
    }
    addSurfacePass(graph, frame, scene, "bump", std::move(list));
}

} // namespace texel
