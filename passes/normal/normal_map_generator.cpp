#include "passes/normal/normal_map_generator.h"

#include "passes/height/height_field.h"
#include "shaders/normal/derive_function.comp.h"
#include "shaders/normal/derive_image.comp.h"

#include <cmath>
#include <cstdio>

namespace texel {
namespace {

struct DeriveParams {
    glm::ivec2 size;
    glm::vec2 strength;
};

// GpuScene asks about every material; only the normal technique declares normal_map.
bool wantsDerived(const Material& m) {
    return m.technique == "normal" && !m.params.isImage("normal_map") &&
           m.params.choice("normal_map") == "derived";
}

} // namespace

glm::vec2 derivedNormalStrength(const Material& m) {
    return float(m.params.number("height_scale")) * glm::abs(m.uvScale) / 2.0f;
}

NormalMapGenerator::NormalMapGenerator(Context& ctx, SamplerCache& samplers, MipGenerator& mips)
    : mips_(mips),
      pass_(ctx, samplers, mips,
            {"normal map", spirvOf(spv_normal_derive_image_comp),
             spirvOf(spv_normal_derive_function_comp), sizeof(DeriveParams),
             // Averaged normals: each level's are shorter than 1; the shader renormalizes.
             MipFilter::Box}) {}

std::optional<DerivedImage> NormalMapGenerator::plan(const Material& material,
                                                     const Image* height) const {
    if (!wantsDerived(material)) return std::nullopt;
    const glm::vec2 a = derivedNormalStrength(material);
    char strength[64];
    std::snprintf(strength, sizeof strength, "%.9g %.9g", a.x, a.y);
    // The full path of an image (its file name alone could repeat), the name of a function.
    return heightDerivedImage(
        "normal_map",
        "normal from " + (height ? heightImageKey(material) : heightFieldName(material)) +
            " strength " + strength,
        "normal from " + heightFieldName(material), VK_FORMAT_R8G8B8A8_UNORM,
        height ? height->desc().width : kFunctionNormalMapSize,
        height ? height->desc().height : kFunctionNormalMapSize, mips_);
}

ImageHandle NormalMapGenerator::record(RenderGraph& graph, const Material& material,
                                       ImageHandle height, ImageHandle target,
                                       const ImageDesc& desc) {
    const DeriveParams params{{int32_t(desc.width), int32_t(desc.height)},
                              derivedNormalStrength(material)};
    return pass_.record(graph, material, height, target, desc,
                        std::as_bytes(std::span(&params, 1)));
}

DerivedImageRecorder NormalMapGenerator::recorder() {
    return derivedImageRecorder(*this);
}

} // namespace texel
