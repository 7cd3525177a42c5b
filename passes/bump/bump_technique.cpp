#include "passes/bump/bump_technique.h"

#include "engine/core/error.h"
#include "engine/mesh/teapot.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/surface_pass.h"
#include "passes/frame/mesh_draw.h"
#include "passes/height/height_field.h"
#include "shaders/bump/bump.frag.h"
#include "shaders/bump/bump.vert.h"

namespace texel {
namespace {

const std::vector<std::string> kViews = {"lit", "normals"};

// The shader's SURFACE: 0 the mesh's tangent frame, else a built-in shape's exact Pu, Pv.
int surfaceOf(const MeshInstance& mesh) {
    if (!mesh.file.empty()) return 0;
    if (mesh.shape == "plane") return 1;
    if (mesh.shape == "sphere") return 2;
    if (mesh.shape == "torus") return 3;
    if (mesh.shape == "teapot") return 4;
    if (mesh.shape == "cylinder") return 5;
    return 0;
}

int indexOf(const std::vector<std::string>& names, const std::string& name) {
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return int(i);
    throw Error("bump: '" + name + "' was not checked against its declaration");
}

} // namespace

std::vector<ParamDecl> bumpParams() {
    ParamDecl view;
    view.name = "bump_view";
    view.type = ParamType::Choice;
    view.choices = kViews;
    view.defaultValue = std::string("lit");
    view.doc = "lit: the base texture lit with the perturbed normal; normals: that world-space "
               "normal as a colour (n * 0.5 + 0.5)";
    std::vector<ParamDecl> params = heightFieldParams();
    params.push_back(view);
    return params;
}

BumpTechnique::BumpTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})) {}

const Pipeline& BumpTechnique::pipelineFor(const MeshInstance& mesh,
                                           const FrameVariant& variant) const {
    const Material& m = mesh.material;
    if (m.mapping != Mapping::UV)
        throw InputError("technique 'bump' draws with the mesh's uv: material.mapping must be "
                         "'uv'");
    if (m.filter != "trilinear")
        throw InputError("technique 'bump' samples its base texture trilinearly: "
                         "material.filter must be 'trilinear', got '" +
                         m.filter + "'");
    const int surface = surfaceOf(mesh);
    const int height = heightFieldKind(m);
    const int albedo = int(functionTextureOf(m.texture));
    const int view = indexOf(kViews, m.params.choice("bump_view"));
    const int key = (((surface * 8 + height) * 16 + albedo) * 2 + view) * 2 + variant.shadows;
    std::unique_ptr<Pipeline>& slot = pipelines_[key];
    if (slot) return *slot;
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
                if (r.images.count("height")) b.read(r.images.at("height"), Access::SampledFragment);
                // Binding 3: the teapot's patches; for other meshes (which read none) the SAT
                // placeholder, a zero storage buffer (bump filters trilinearly: no real SAT).
                b.read(r.patches.valid() ? r.patches : r.satTable,
                       Access::StorageBufferReadGraphics);
                out.draws.push_back(r);
            }
        },
        [&scene, pipelines, constants, sampler = sampler_,
         indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
            for (size_t k = 0; k < indices.size(); ++k) {
                const GpuDraw& draw = scene.draws()[indices[k]];
                const DrawResources& r = d.draws[k];
                VkDescriptorImageInfo tex{sampler, res.view(r.texture),
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                // A function height field reads no image: the base texture stands in.
                auto height = r.images.find("height");
                VkDescriptorImageInfo heightMap{
                    sampler, res.view(height != r.images.end() ? height->second : r.texture),
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorBufferInfo patches{
                    res.buffer(r.patches.valid() ? r.patches : r.satTable), 0, VK_WHOLE_SIZE};
                VkWriteDescriptorSet writes[] = {frameSet.uniformsWrite(), imageWrite(1, &tex),
                                                 imageWrite(2, &heightMap),
                                                 bufferWrite(3, &patches, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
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
