#include "passes/bump/bump_technique.h"

#include "engine/core/error.h"
#include "engine/mesh/teapot.h"
#include "engine/render/builtin_textures.h"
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
    params.push_back(choiceParam("bump_view", kViews,
                                 "lit: the base texture lit with the perturbed normal; normals: "
                                 "that world-space normal as a colour (n * 0.5 + 0.5)"));
    return params;
}

void checkBumpMesh(const MeshInstance& mesh) {
    const Material& m = mesh.material;
    if (m.mapping != Mapping::UV)
        throw InputError("technique 'bump' draws with the mesh's uv: material.mapping must be "
                         "'uv'");
    if (m.filter != "trilinear")
        throw InputError("technique 'bump' samples its base texture trilinearly: "
                         "material.filter must be 'trilinear', got '" +
                         m.filter + "'");
}

BumpTechnique::BumpTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})) {}

int BumpTechnique::variantOf(const MeshInstance& mesh, const FrameVariant& variant) {
    const Material& m = mesh.material;
    const int surface = int(parametricSurfaceOf(mesh, true));
    const int height = heightFieldKind(m);
    const int albedo = int(functionTextureOf(m.texture));
    const int view = m.params.choiceIndex("bump_view", kViews);
    return (((surface * 8 + height) * 16 + albedo) * 2 + view) * 2 + variant.shadows;
}

Pipeline BumpTechnique::createPipeline(const MeshInstance& mesh,
                                       const FrameVariant& variant) const {
    const Material& m = mesh.material;
    const int surface = int(parametricSurfaceOf(mesh, true));
    const int height = heightFieldKind(m);
    const int albedo = int(functionTextureOf(m.texture));
    const int view = m.params.choiceIndex("bump_view", kViews);
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "bump " + heightFieldName(m) + " " + kViews[view],
        {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_bump_bump_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
         {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
         {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}},
        sizeof(BumpConstants), variant);
    desc.specialization.set(0, int32_t(surface));
    desc.specialization.set(1, int32_t(height));
    desc.specialization.set(2, int32_t(albedo));
    desc.specialization.set(3, int32_t(view));
    desc.specialization.set(4, int32_t((kTeapotSegments + 1) * (kTeapotSegments + 1)));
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
            pipelines_.prepare(variantOf(mesh, variant),
                               [&] { return createPipeline(mesh, variant); });
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void BumpTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                           std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        const DrawResources& r = frame.scene.draws[i];
        const TechniqueParams& p = draw.instance->material.params;
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = &pipelines_.at(variantOf(*draw.instance, frame.variant), "bump");
        d.setConstants(
            BumpConstants{draw.constants, glm::vec4(float(p.number("height_scale")),
                                                    float(p.number("height_bias")), 0, 0)});
        // A function height field reads no image: the base texture stands in. Binding 3: the
        // teapot's patches; for other meshes (which read none) the SAT placeholder, a zero
        // storage buffer (bump filters trilinearly: no real SAT).
        d.bindings = {SurfaceBinding::sampled(1, r.texture, sampler_),
                      SurfaceBinding::sampled(2, imageOrTexture(r, "height"), sampler_),
                      SurfaceBinding::storage(3, r.patches.valid() ? r.patches : r.satTable)};
    }
    addSurfacePass(graph, frame, scene, "bump", std::move(list));
}

} // namespace texel
