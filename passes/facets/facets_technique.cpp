#include "passes/facets/facets_technique.h"

#include "passes/frame/surface_draws.h"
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
    return {choiceParam("facets_view", kViews,
                        "lit: the material colour, flat-shaded and lit; normals: the facet normal "
                        "as a colour (n * 0.5 + 0.5)")};
}

FacetsTechnique::FacetsTechnique(Context& ctx, SamplerCache&) : ctx_(ctx) {}

std::pair<int, FrameVariant> FacetsTechnique::variantOf(const Material& material,
                                                        const FrameVariant& variant) {
    const int view = viewOf(material);
    FrameVariant frame = variant;
    frame.shadows = view == 0 && variant.shadows;
    return {view, frame};
}

Pipeline FacetsTechnique::createPipeline(const std::pair<int, FrameVariant>& key) const {
    const auto& [view, frame] = key;
    GraphicsPipelineDesc desc =
        surfacePipelineDesc("facets " + kViews[view] + (frame.shadows ? "" : " unshadowed"),
                            {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                             {spirvOf(spv_facets_facets_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
                            {}, sizeof(DrawConstants), frame);
    desc.specialization.set(0, int32_t(view));
    return createGraphicsPipeline(ctx_, desc);
}

void FacetsTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        const auto key = variantOf(scene.draws()[i].instance->material, variant);
        resolved_.set(i, &pipelines_.prepare(key, [&] { return createPipeline(key); }));
    }
}

void FacetsTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = resolved_.at(i, "facets");
        d.setConstants(scene.draws()[i].constants);
    }
    addSurfacePass(graph, frame, scene, "facets", std::move(list));
}

} // namespace texel
