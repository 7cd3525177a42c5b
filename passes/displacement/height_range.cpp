#include "passes/displacement/height_range.h"

#include "passes/height/height_field.h"
#include "shaders/displacement/height_range_function.comp.h"
#include "shaders/displacement/height_range_image.comp.h"

#include <glm/glm.hpp>

#include <memory>

namespace texel {

bool wantsHeightRange(const Material& m) {
    const TechniqueParams& p = m.params;
    // A height image: a file, or a procedural height baked at upload (texture = "spectral").
    return m.technique == "displacement" && heightIsImage(m) &&
           p.choice("displacement_path") == "tessellation" && p.number("tess_error_pixels") > 0.0 &&
           p.number("tess_uniform_level") == 0.0 && p.choice("tess_error_bound") == "range";
}

HeightRangeChain::HeightRangeChain(Context& ctx, SamplerCache& samplers, MipGenerator& mips)
    : mips_(mips), pass_(ctx, samplers, mips,
                         {"height range", spirvOf(spv_displacement_height_range_image_comp),
                          spirvOf(spv_displacement_height_range_function_comp), sizeof(glm::ivec2),
                          MipFilter::Max}) {}

std::optional<DerivedImage> HeightRangeChain::plan(const Material& material,
                                                   const Image* height) const {
    if (!wantsHeightRange(material) || !height) return std::nullopt;
    // Keyed by the image's full path or the baked height's key: every material with that
    // height shares the chain.
    return heightDerivedImage("height_range", "height range of " + heightImageKey(material),
                              "height range of " + heightFieldName(material),
                              VK_FORMAT_R32G32B32A32_SFLOAT, height->desc().width,
                              height->desc().height, mips_);
}

ImageHandle HeightRangeChain::record(RenderGraph& graph, const Material& material,
                                     ImageHandle height, ImageHandle target,
                                     const ImageDesc& desc) {
    const glm::ivec2 size{int32_t(desc.width), int32_t(desc.height)};
    return pass_.record(graph, material, height, target, desc, std::as_bytes(std::span(&size, 1)));
}

DerivedImageRecorder HeightRangeChain::recorder() {
    return derivedImageRecorder(*this);
}

DerivedImageRecorder heightRangeRecorder(Context& ctx, SamplerCache& samplers, MipGenerator& mips) {
    auto chain = std::make_shared<HeightRangeChain>(ctx, samplers, mips);
    DerivedImageRecorder r;
    r.plan = [chain](const Material& m, const Image* height, const DerivedMesh&) {
        return chain->plan(m, height);
    };
    r.record = [chain](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                       const ImageDesc& desc, const DerivedMesh&) {
        return chain->record(g, m, height, target, desc);
    };
    return r;
}

} // namespace texel
