#include "passes/height/height_field.h"

#include "engine/core/error.h"
#include "engine/scene/solid_texture.h"

namespace texel {
namespace {

// Index = TEXEL_HEIGHT_* - 1 (TEXEL_HEIGHT_IMAGE is 0).
const std::vector<std::string> kHeightFunctions = {"sine", "dome", "box"};

} // namespace

std::vector<ParamDecl> heightFieldParams() {
    return {
        imageParam("height", MapKind::Height, kHeightFunctions,
                   "the height field h in [0, 1] over each tile of uv_scale * uv: sine "
                   "(egg-crate bumps and dips), dome (a round bump per tile), box (a raised "
                   "square with smoothstep edges), all with exact derivatives; or a gray "
                   "image (black 0, white 1), differentiated by central differences"),
        numberParam("height_scale", 0.0, 10.0, 0.02,
                    "object units from h = 0 to h = 1, along the outward normal"),
        numberParam("height_bias", -1.0, 1.0, 0.0,
                    "added to h before scaling, F = height_scale * (h + height_bias); moves the "
                    "surface, not its slope, so a bump-mapped image does not change")};
}

std::vector<ParamDecl> heightFieldParamsWithSolid() {
    std::vector<ParamDecl> params = heightFieldParams();
    params[0].choices.push_back(kSolidHeight);
    params[0].doc += "; or solid: the material's solid texture at the object point (noise, fbm, "
                     "turbulence, sines: its grey value; wood: the ring darkness; marble: the vein "
                     "ramp's input) with its analytic gradient";
    return params;
}

void checkSolidHeight(const Material& m) {
    if (m.params.isImage("height") || m.params.choice("height") != kSolidHeight) return;
    // Spectral and sweep have no analytic height (solid_textures.glsl's solidHeight).
    const SolidTexture kind = solidTextureOf(m.texture);
    if (kind == SolidTexture::None || kind == SolidTexture::Spectral || kind == SolidTexture::Sweep)
        throw InputError("material.height 'solid' is the material's solid texture: "
                         "material.texture must be noise, fbm, turbulence, wood, marble or sines, got '" +
                         m.texture + "'");
    if (isSolidAtUv(m) || isBakedSolid(m))
        throw InputError("material.height 'solid' needs solid_space 'object' and solid_eval "
                         "'analytic' (its gradient is the noise's own)");
}

int heightFieldKind(const Material& material) {
    if (material.params.isImage("height")) return 0;
    const std::string& name = material.params.choice("height");
    if (name == kSolidHeight) return kSolidHeightKind;
    for (size_t i = 0; i < kHeightFunctions.size(); ++i)
        if (kHeightFunctions[i] == name) return int(i) + 1;
    throw Error("height '" + name + "' was not checked against its declaration");
}

std::string heightFieldName(const Material& material) {
    if (material.params.isImage("height"))
        return std::filesystem::path(material.params.choice("height")).filename().string();
    return material.params.choice("height");
}

} // namespace texel
