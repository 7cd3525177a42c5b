#include "passes/parallax/height_max.h"

#include "passes/height/height_field.h"
#include "shaders/parallax/height_max_function.comp.h"
#include "shaders/parallax/height_max_image.comp.h"

#include <glm/glm.hpp>

namespace texel {
namespace {

struct MaxParams {
    glm::ivec2 size;
    uint32_t depthMap;
};

} // namespace

bool heightStoresDepth(const Material& m) {
    return m.params.values().count("parallax_map") && m.params.isImage("height") &&
           m.params.choice("parallax_map") == "depth";
}

bool wantsHeightMax(const Material& m) {
    return (m.technique == "relief" && m.params.choice("relief_accel") == "quadtree") ||
           (m.technique == "pom" && m.params.values().count("pom_accel") &&
            m.params.choice("pom_accel") == "max");
}

HeightMaxChain::HeightMaxChain(Context& ctx, SamplerCache& samplers, MipGenerator& mips)
    : mips_(mips),
      pass_(ctx, samplers, mips,
            {"height max", spirvOf(spv_parallax_height_max_image_comp),
             spirvOf(spv_parallax_height_max_function_comp), sizeof(MaxParams), MipFilter::Max}) {}

std::optional<DerivedImage> HeightMaxChain::plan(const Material& material,
                                                 const Image* height) const {
    if (!wantsHeightMax(material)) return std::nullopt;
    const bool depth = heightStoresDepth(material);
    // The full path of an image (its file name alone could repeat), the name of a function;
    // the full chain, down to the tile's 1x1.
    return heightDerivedImage(
        "height_max",
        "height max of " + (height ? heightImageKey(material) : heightFieldName(material)) +
            (depth ? " (depth map)" : ""),
        "height max of " + heightFieldName(material), VK_FORMAT_R32G32B32A32_SFLOAT,
        height ? height->desc().width : kFunctionMaxSize,
        height ? height->desc().height : kFunctionMaxSize, mips_);
}

ImageHandle HeightMaxChain::record(RenderGraph& graph, const Material& material, ImageHandle height,
                                   ImageHandle target, const ImageDesc& desc) {
    const MaxParams params{
        {int32_t(desc.width), int32_t(desc.height)},
        uint32_t(height.valid() && heightStoresDepth(material))};
    return pass_.record(graph, material, height, target, desc,
                        std::as_bytes(std::span(&params, 1)));
}

DerivedImageRecorder HeightMaxChain::recorder() {
    return derivedImageRecorder(*this);
}

} // namespace texel
