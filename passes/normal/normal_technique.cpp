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
    for (ParamDecl& d : bakedHeightParams())
        params.push_back(std::move(d));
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

void checkNormalMesh(const MeshInstance& mesh) {
    checkSolidHeight(mesh.material); // a solid height is baked over uv (height_field.h)
    // A rotated normal map would need its tangent-space xy rotated into the mesh's T, B.
    if (mesh.material.uvRotate != 0.0f)
        throw InputError("technique 'normal' reads the normal map along the mesh's u and v: "
                         "material.uv_rotate must be 0");
}

NormalTechnique::NormalTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers) {}

Pipeline NormalTechnique::createPipeline(const Key& key) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    bindings.push_back(
        {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "normal " + kGreen[key.green] + " " + kViews[key.view] + " " + key.material.name(),
        {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_normal_normal_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        bindings, sizeof(NormalConstants), key.frame);
    desc.specialization.set(0, int32_t(key.surface));
    desc.specialization.set(3, int32_t(key.view));
    desc.specialization.set(4, int32_t(key.green));
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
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
            const MeshInstance& mesh = *scene.draws()[i].instance;
            const Material& m = mesh.material;
            // A derived map is written in the OpenGL convention.
            const bool file = m.params.isImage("normal_map");
            const Key key{int(parametricSurfaceOf(mesh, false)),
                          m.params.choiceIndex("normal_view", kViews),
                          file ? m.params.choiceIndex("normal_green", kGreen) : 0,
                          MaterialKey::of(m), variant};
            // A glTF normal texture's sampler wraps as the file says; a derived map repeats.
            resolved_.set(
                i, {&pipelines_.prepare(key, [&] { return createPipeline(key); }),
                    materialSamplers_.resolve(m, scene.draws()[i]),
                    file ? materialSamplers_.forImage(m.params.choice("normal_map")) : sampler_});
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void NormalTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, "normal");
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.pipeline;
        d.setConstants(NormalConstants{scene.draws()[i].constants, glm::vec4(0)});
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        d.bindings.push_back(
            SurfaceBinding::sampled(6, r.images.at("normal_map"), s.normalSampler));
    }
    addSurfacePass(graph, frame, scene, "normal", std::move(list));
}

} // namespace texel
