#include "passes/facets/facets_technique.h"

#include "passes/frame/mesh_draw.h"
#include "passes/frame/surface_pass.h"
#include "shaders/facets/facets.frag.h"
#include "shaders/forward/mesh.vert.h"

namespace texel {
namespace {

const std::vector<std::string> kViews = {"lit", "normals"};

int viewOf(const Material& m) {
    const std::string& v = m.params.choice("facets_view");
    return v == "normals" ? 1 : 0;
}

} // namespace

std::vector<ParamDecl> facetsParams() {
    ParamDecl view;
    view.name = "facets_view";
    view.type = ParamType::Choice;
    view.choices = kViews;
    view.defaultValue = std::string("lit");
    view.doc = "lit: the material colour, flat-shaded and lit; normals: the facet normal as a "
               "colour (n * 0.5 + 0.5)";
    return {view};
}

FacetsTechnique::FacetsTechnique(Context& ctx, SamplerCache&) : ctx_(ctx) {}

std::pair<int, bool> FacetsTechnique::variantOf(const Material& material,
                                                const FrameVariant& variant) {
    const int view = viewOf(material);
    return {view, view == 0 && variant.shadows};
}

Pipeline FacetsTechnique::createPipeline(std::pair<int, bool> key) const {
    const auto [view, shadows] = key;
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "facets " + kViews[view] + (shadows ? "" : " unshadowed"),
        {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_facets_facets_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        {}, sizeof(DrawConstants), FrameVariant{.shadows = shadows});
    desc.specialization.set(0, int32_t(view));
    return createGraphicsPipeline(ctx_, desc);
}

void FacetsTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        const auto key = variantOf(scene.draws()[i].instance->material, variant);
        pipelines_.prepare(key, [&] { return createPipeline(key); });
    }
}

void FacetsTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    struct Data {
        SurfaceTargets targets;
        std::vector<DrawResources> draws;
    };
    std::vector<const Pipeline*> pipelines;
    for (uint32_t i : draws)
        pipelines.push_back(
            &pipelines_.at(variantOf(scene.draws()[i].instance->material, frame.variant),
                           "facets"));
    const Data& data = graph.addPass<Data>(
        "facets", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.targets = SurfaceTargets::declare(b, frame);
            for (uint32_t i : draws) {
                readMesh(b, frame.scene.draws[i]);
                out.draws.push_back(frame.scene.draws[i]);
            }
        },
        [&scene, pipelines, indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
            VkWriteDescriptorSet writes[] = {frameSet.uniformsWrite(), frameSet.shadowMapsWrite()};
            for (size_t k = 0; k < indices.size(); ++k) {
                const GpuDraw& draw = scene.draws()[indices[k]];
                pipelines[k]->bind(cmd);
                pipelines[k]->push(cmd, writes);
                pipelines[k]->pushConstants(cmd, draw.constants);
                drawMesh(cmd, res, d.draws[k], draw);
            }
        });
    data.targets.storeInto(frame);
}

} // namespace texel
