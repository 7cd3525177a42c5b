#include "passes/normal/normal_technique.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/parametric_surface.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "passes/height/height_field.h"
#include "shaders/normal/normal.frag.h"
// The vertex stage is bump's: the same outputs (world position, uv, object-space frame) and the
// same push-constant layout (DrawConstants + one vec4).
#include "shaders/bump/bump.vert.h"

namespace texel {
namespace {

const std::vector<std::string> kViews = {"lit", "normals"};
const std::vector<std::string> kGreen = {"opengl", "directx"};

struct NormalConstants {
    DrawConstants draw;
    glm::vec4 unused; // the bump vertex shader's push-constant layout
};
static_assert(sizeof(NormalConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

} // namespace

std::vector<ParamDecl> normalParams() {
    std::vector<ParamDecl> params = heightFieldParams();
    params.push_back(imageParam(
        "normal_map", MapKind::Normal, {"derived"},
        "a tangent-space normal map image (rgb = n * 0.5 + 0.5, read as data, trilinear with a "
        "box mip chain, renormalized), or derived: computed once in the upload from height "
        "(central differences of an image), n = normalize(-a dh/ds, a dh/dt, 1) with a = "
        "height_scale * abs(uv_scale) / 2, which equals bump's normal on the built-in plane"));
    params.push_back(choiceParam("normal_green", kGreen,
                                 "the normal map file's green convention: opengl, +green points "
                                 "up the image (towards -v); directx, down the image (+v); "
                                 "derived maps are opengl whatever this says")
                         .readWhenImageFile("normal_map"));
    params.push_back(choiceParam("normal_view", kViews,
                                 "lit: the base texture lit with the mapped normal; normals: "
                                 "that world-space normal as a colour (n * 0.5 + 0.5)"));
    return params;
}

NormalTechnique::NormalTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})) {}

const Pipeline& NormalTechnique::pipelineFor(const MeshInstance& mesh, const FrameVariant& variant,
                                             bool create) const {
    const Material& m = mesh.material;
    if (m.mapping != Mapping::UV)
        throw InputError("technique 'normal' draws with the mesh's uv: material.mapping must be "
                         "'uv'");
    if (m.filter != "trilinear")
        throw InputError("technique 'normal' samples its textures trilinearly: material.filter "
                         "must be 'trilinear', got '" +
                         m.filter + "'");
    // A rotated normal map would need its tangent-space xy rotated into the mesh's T, B.
    if (m.uvRotate != 0.0f)
        throw InputError("technique 'normal' reads the normal map along the mesh's u and v: "
                         "material.uv_rotate must be 0");
    const int surface = int(parametricSurfaceOf(mesh, false));
    const int albedo = int(functionTextureOf(m.texture));
    const int view = m.params.choiceIndex("normal_view", kViews);
    // A derived map is written in the OpenGL convention.
    const bool file = m.params.isImage("normal_map");
    const int green = file ? m.params.choiceIndex("normal_green", kGreen) : 0;
    const int key = (((surface * 16 + albedo) * 2 + view) * 2 + green) * 2 + variant.shadows;
    if (!create) return pipelines_.at(key, "normal");
    return pipelines_.prepare(key, [&] {
        GraphicsPipelineDesc desc = surfacePipelineDesc(
            "normal " + kGreen[green] + " " + kViews[view],
            {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
             {spirvOf(spv_normal_normal_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
            {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
             {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
            sizeof(NormalConstants), variant);
        desc.specialization.set(0, int32_t(surface));
        desc.specialization.set(2, int32_t(albedo));
        desc.specialization.set(3, int32_t(view));
        desc.specialization.set(4, int32_t(green));
        return createGraphicsPipeline(ctx_, desc);
    });
}

void NormalTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant& variant) const {
    // Draw i is mesh i of the scene: name it in the message.
    for (uint32_t i : draws) {
        try {
            if (!scene.draws()[i].mesh->hasUVs)
                throw InputError("technique 'normal' needs the mesh's uv (a tangent frame): this "
                                 "OBJ has no texture coordinates");
            if (!scene.draws()[i].images.count("normal_map"))
                throw Error("technique 'normal': the upload made no normal map");
            pipelineFor(*scene.draws()[i].instance, variant, true);
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void NormalTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = &pipelineFor(*draw.instance, frame.variant, false);
        d.setConstants(NormalConstants{draw.constants, glm::vec4(0)});
        d.bindings = {SurfaceBinding::sampled(1, r.texture, sampler_),
                      SurfaceBinding::sampled(2, r.images.at("normal_map"), sampler_)};
    }
    addSurfacePass(graph, frame, scene, "normal", std::move(list));
}

} // namespace texel
