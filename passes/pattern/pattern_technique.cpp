#include "passes/pattern/pattern_technique.h"

#include "engine/core/error.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/forward/mesh.vert.h"
#include "shaders/pattern/pattern_function.frag.h"
#include "shaders/pattern/pattern_image.frag.h"

#include <algorithm>

namespace texel {
namespace {

// TEXEL_DECAL_*: the index in decalPatternNames(); past them (kImagePattern) an image.
const int kImagePattern = int(decalPatternNames().size());
int patternOf(const Material& m) {
    if (m.params.isImage("pattern")) return kImagePattern;
    const std::string& p = m.params.choice("pattern");
    const auto& names = decalPatternNames();
    return int(std::find(names.begin(), names.end(), p) - names.begin());
}

} // namespace

std::vector<ParamDecl> patternParams() {
    ParamDecl pattern = imageParam(
        "pattern", MapKind::Pattern, decalPatternNames(),
        "the decal pattern tiled over uv_scale * uv (as [[decal]] pattern, a built-in or an "
        "image): white where its alpha is 0, the material colour (times an image's RGB) where "
        "it is 1");
    pattern.defaultValue = std::string("dome"); // the decals' default shape, not the first
    return {pattern};
}

// Image patterns tile: repeat addressing, trilinear.
PatternTechnique::PatternTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})) {}

Pipeline PatternTechnique::createPipeline(int pattern, const FrameVariant& variant) const {
    const bool image = pattern == kImagePattern;
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "pattern " + (image ? std::string("image") : decalPatternNames()[pattern]),
        {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {image ? spirvOf(spv_pattern_pattern_image_frag)
                : spirvOf(spv_pattern_pattern_function_frag),
          VK_SHADER_STAGE_FRAGMENT_BIT}},
        image ? std::vector<DescriptorBinding>{{6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                VK_SHADER_STAGE_FRAGMENT_BIT}}
              : std::vector<DescriptorBinding>{},
        sizeof(DrawConstants), variant);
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
        resolved_.set(i, &pipelines_.prepare({pattern, variant},
                                             [&] { return createPipeline(pattern, variant); }));
    }
}

void PatternTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                              std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = resolved_.at(i, "pattern");
        d.setConstants(scene.draws()[i].constants);
        // An image pattern's pipeline has binding 6 (a technique's first own binding, after the
        // material module's 1-5, which the pattern does not use); the functions' have none.
        const DrawResources& r = frame.scene.draws[i];
        if (auto image = r.images.find("pattern"); image != r.images.end())
            d.bindings = {SurfaceBinding::sampled(6, image->second, sampler_)};
    }
    addSurfacePass(graph, frame, scene, "pattern", std::move(list));
}

} // namespace texel
