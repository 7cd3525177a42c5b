#include "passes/pattern/pattern_technique.h"

#include "engine/core/error.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/forward/mesh.vert.h"
#include "shaders/pattern/pattern.frag.h"

#include <algorithm>

namespace texel {
namespace {

// TEXEL_DECAL_*: the index in decalPatternNames().
int patternOf(const Material& m) {
    const std::string& p = m.params.choice("pattern");
    const auto& names = decalPatternNames();
    return int(std::find(names.begin(), names.end(), p) - names.begin());
}

} // namespace

std::vector<ParamDecl> patternParams() {
    ParamDecl pattern;
    pattern.name = "pattern";
    pattern.type = ParamType::Choice;
    pattern.choices = decalPatternNames();
    pattern.defaultValue = std::string("dome");
    pattern.doc = "the decal pattern tiled over uv_scale * uv (as [[decal]] pattern): white where "
                  "its alpha is 0, the material colour where it is 1";
    return {pattern};
}

PatternTechnique::PatternTechnique(Context& ctx, SamplerCache&) : ctx_(ctx) {}

Pipeline PatternTechnique::createPipeline(int pattern, const FrameVariant& variant) const {
    GraphicsPipelineDesc desc =
        surfacePipelineDesc("pattern " + decalPatternNames()[pattern],
                            {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                             {spirvOf(spv_pattern_pattern_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
                            {}, sizeof(DrawConstants), FrameVariant{.shadows = variant.shadows});
    desc.specialization.set(0, int32_t(pattern));
    return createGraphicsPipeline(ctx_, desc);
}

void PatternTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                               const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        if (!draw.mesh->hasUVs)
            throw InputError("'mesh." + std::to_string(i) +
                             "': technique 'pattern' draws with the mesh's uv: it has none");
        const int pattern = patternOf(draw.instance->material);
        pipelines_.prepare({pattern, variant.shadows},
                           [&] { return createPipeline(pattern, variant); });
    }
}

void PatternTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = &pipelines_.at({patternOf(draw.instance->material), frame.variant.shadows}, "pattern");
        d.setConstants(draw.constants);
    }
    addSurfacePass(graph, frame, scene, "pattern", std::move(list));
}

} // namespace texel
