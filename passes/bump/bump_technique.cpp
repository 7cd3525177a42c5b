#include "passes/bump/bump_technique.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/surface_pass.h"
#include "passes/frame/mesh_draw.h"
#include "shaders/bump/bump.frag.h"
#include "shaders/bump/bump.vert.h"

namespace texel {
namespace {

// Index = TEXEL_HEIGHT_* - 1 (0 is kept for height images).
const std::vector<std::string> kHeights = {"sine", "dome", "box"};
const std::vector<std::string> kViews = {"lit", "normals"};

// The shader's SURFACE: 0 the mesh's tangent frame, else a built-in shape's exact Pu, Pv.
int surfaceOf(const MeshInstance& mesh) {
    if (mesh.shape == "plane") return 1;
    if (mesh.shape == "sphere") return 2;
    if (mesh.shape == "torus") return 3;
    return 0;
}

int indexOf(const std::vector<std::string>& names, const std::string& name) {
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return int(i);
    throw Error("bump: '" + name + "' was not checked against its declaration");
}

ParamDecl number(const char* name, double min, double max, double value, const char* doc) {
    ParamDecl d;
    d.name = name;
    d.type = ParamType::Float;
    d.min = min;
    d.max = max;
    d.defaultValue = value;
    d.doc = doc;
    return d;
}

} // namespace

std::vector<ParamDecl> bumpParams() {
    ParamDecl height;
    height.name = "height";
    height.type = ParamType::Choice;
    height.choices = kHeights;
    height.defaultValue = std::string("sine");
    height.doc = "the height field h in [0, 1] over each tile of uv_scale * uv: sine (egg-crate "
                 "bumps and dips), dome (a round bump per tile), box (a raised square with "
                 "smoothstep edges); exact derivatives";
    ParamDecl view;
    view.name = "bump_view";
    view.type = ParamType::Choice;
    view.choices = kViews;
    view.defaultValue = std::string("lit");
    view.doc = "lit: the base texture lit with the perturbed normal; normals: that world-space "
               "normal as a colour (n * 0.5 + 0.5)";
    return {height,
            number("height_scale", 0.0, 10.0, 0.02,
                   "object units from h = 0 to h = 1, along the outward normal"),
            number("height_bias", -1.0, 1.0, 0.0,
                   "added to h before scaling, F = height_scale * (h + height_bias); moves the "
                   "surface, not its slope, so a bump-mapped image does not change"),
            view};
}

BumpTechnique::BumpTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})) {}

const Pipeline& BumpTechnique::pipelineFor(const MeshInstance& mesh,
                                           const FrameVariant& variant) const {
    const Material& m = mesh.material;
    if (mesh.shape == "teapot")
        throw InputError("technique 'bump' needs the mesh's uv (Pu, Pv): the teapot has none");
    if (m.mapping != Mapping::UV)
        throw InputError("technique 'bump' draws with the mesh's uv: material.mapping must be "
                         "'uv'");
    if (m.filter != "trilinear")
        throw InputError("technique 'bump' samples its base texture trilinearly: "
                         "material.filter must be 'trilinear', got '" +
                         m.filter + "'");
    const int surface = surfaceOf(mesh);
    const int height = 1 + indexOf(kHeights, m.params.choice("height"));
    const int albedo = int(functionTextureOf(m.texture));
    const int view = indexOf(kViews, m.params.choice("bump_view"));
    const int key = (((surface * 8 + height) * 16 + albedo) * 2 + view) * 2 + variant.shadows;
    std::unique_ptr<Pipeline>& slot = pipelines_[key];
    if (slot) return *slot;
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "bump " + m.params.choice("height") + " " + kViews[view],
        {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_bump_bump_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
        sizeof(BumpConstants), variant);
    desc.specialization.set(0, int32_t(surface));
    desc.specialization.set(1, int32_t(height));
    desc.specialization.set(2, int32_t(albedo));
    desc.specialization.set(3, int32_t(view));
    slot = std::make_unique<Pipeline>(createGraphicsPipeline(ctx_, desc));
    return *slot;
}

void BumpTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                            const FrameVariant& variant) const {
    // Draw i is mesh i of the scene: name it in the message.
    for (uint32_t i : draws) {
        try {
            if (!scene.draws()[i].mesh->hasUVs)
                throw InputError("technique 'bump' needs the mesh's uv (Pu, Pv): this OBJ has "
                                 "no texture coordinates");
            pipelineFor(*scene.draws()[i].instance, variant);
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void BumpTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                           std::span<const uint32_t> draws) const {
    struct Data {
        SurfaceTargets targets;
        std::vector<DrawResources> draws;
    };
    std::vector<const Pipeline*> pipelines;
    std::vector<BumpConstants> constants;
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        const TechniqueParams& p = draw.instance->material.params;
        pipelines.push_back(&pipelineFor(*draw.instance, frame.variant));
        constants.push_back({draw.constants, glm::vec4(float(p.number("height_scale")),
                                                       float(p.number("height_bias")), 0, 0)});
    }
    const Data& data = graph.addPass<Data>(
        "bump", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.targets = SurfaceTargets::declare(b, frame);
            for (uint32_t i : draws) {
                const DrawResources& r = frame.scene.draws[i];
                readMesh(b, r);
                b.read(r.texture, Access::SampledFragment);
                out.draws.push_back(r);
            }
        },
        [&scene, pipelines, constants, sampler = sampler_,
         indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
            for (size_t k = 0; k < indices.size(); ++k) {
                const GpuDraw& draw = scene.draws()[indices[k]];
                VkDescriptorImageInfo tex{sampler, res.view(d.draws[k].texture),
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkWriteDescriptorSet writes[] = {frameSet.uniformsWrite(), imageWrite(1, &tex),
                                                 frameSet.shadowMapsWrite()};
                pipelines[k]->bind(cmd);
                pipelines[k]->push(cmd, writes);
                pipelines[k]->pushConstants(cmd, constants[k]);
                drawMesh(cmd, res, d.draws[k], draw);
            }
        });
    data.targets.storeInto(frame);
}

} // namespace texel
