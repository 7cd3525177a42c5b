#include "passes/height/height_field.h"

#include "engine/core/error.h"
#include "engine/scene/solid_texture.h"
#include "passes/procedural/procedural_height.h"

namespace texel {
namespace {

// Index = TEXEL_HEIGHT_* - 1 (TEXEL_HEIGHT_IMAGE is 0).
const std::vector<std::string> kHeightFunctions = {"sine", "dome", "box"};

} // namespace

std::vector<ParamDecl> heightFieldParams() {
    std::vector<ParamDecl> params = {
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
    params[0].choices.push_back(kSolidHeight);
    params[0].doc +=
        "; or solid: the material's solid texture (noise, noise2d, value-noise, fbm, turbulence, "
        "sines: its grey value; wood: the ring darkness; marble: the vein ramp's input; "
        "spectral3d: its volume's value), which bump, embm and displacement evaluate at the "
        "object point with its analytic gradient (spectral3d's by central differences of the "
        "volume), and normal and the parallax family read baked once at upload into a "
        "height_resolution^2 image (height_space: its slice at (s, 0) over one tile of s, or its "
        "value at each texel's object point over the mesh's uv); or texture spectral's 1/f^beta "
        "field image, for every technique";
    return params;
}

std::vector<ParamDecl> bakedHeightParams() {
    return {
        choiceParam("height_space", {"uv", "object"},
                    "height solid, baked: uv, the solid texture's 2D slice at (s, 0) over one "
                    "tile of s (its colour with solid_space uv); object, its value t(x, y, z) at "
                    "the object-space point of each texel, the mesh rasterized over its uv "
                    "(needs a one-to-one uv in [0, 1]^2, uv_scale 1 and uv_rotate 0; seams are "
                    "dilated 4 texels)")
            .readWhen("height", {kSolidHeight}),
        integerParam("height_resolution", kMinBakedHeightSize, kMaxBakedHeightSize, 512,
                     "height solid, baked: texels per side of the height image (RGBA32F with "
                     "its mip chain, 21 1/3 bytes a texel, plus the derived normal map or "
                     "quadtree; texture spectral's side is spectral_size instead)")
            .readWhen("height", {kSolidHeight})};
}

bool isObjectSpaceHeight(const Material& m) {
    return isBakedHeight(m) && solidTextureOf(m.texture) != SolidTexture::Spectral &&
           m.params.choice("height_space") == "object";
}

bool readsHeightOverUv(const std::string& t) {
    return t == "normal" || t == "parallax" || t == "parallax-limited" || t == "steep" ||
           t == "pom" || t == "relief";
}

bool isBakedHeight(const Material& m) {
    // GpuScene's recorders ask about every material: only the height techniques declare it.
    if (!m.params.values().count("height")) return false;
    if (m.params.isImage("height") || m.params.choice("height") != kSolidHeight) return false;
    return solidTextureOf(m.texture) == SolidTexture::Spectral || readsHeightOverUv(m.technique);
}

bool heightIsImage(const Material& m) {
    return m.params.isImage("height") || isBakedHeight(m);
}

std::string heightImageKey(const Material& m) {
    if (m.params.isImage("height")) return m.params.choice("height");
    return isBakedHeight(m) ? bakedHeightKey(m) : std::string();
}

void checkSolidHeight(const Material& m) {
    if (m.params.isImage("height") || m.params.choice("height") != kSolidHeight) return;
    const SolidTexture kind = solidTextureOf(m.texture);
    // The spectral field is an image over s: a height image for every technique.
    if (kind == SolidTexture::Spectral) {
        for (const char* key : {"height_space", "height_resolution"})
            if (m.params.given(key))
                throw InputError(std::string("material.") + key +
                                 " does nothing for texture 'spectral': its field is an image "
                                 "over s of spectral_size texels a side");
        return;
    }
    // The 3D field is a baked volume (always solid_eval "baked"), a height like the functions
    // of the point: bump, embm and displacement read it at the object point (its gradient by
    // central differences, shaders/common/solid_volume.glsl), normal and the parallax family
    // bake it over uv as they bake a function (passes/procedural/procedural_height.h).
    const bool volume = kind == SolidTexture::Spectral3d;
    // A sweep's profile is sampled per fragment: it has no height (solidHeight).
    // checker3d is piecewise constant: its gradient is 0 wherever it is defined.
    if (kind == SolidTexture::None || kind == SolidTexture::Sweep ||
        kind == SolidTexture::Checker3d)
        throw InputError(
            "material.height 'solid' is the material's solid texture: "
            "material.texture must be noise, noise2d, value-noise, fbm, turbulence, wood, "
            "marble, sines, spectral or spectral3d, got '" +
            m.texture + "'");
    if (readsHeightOverUv(m.technique)) {
        if (isBakedSolid(m) && !volume)
            throw InputError("material.solid_eval must be 'analytic' for height 'solid' in "
                             "technique '" +
                             m.technique + "' (the height is baked over uv, not in 3D)");
        if (m.params.choice("height_space") == "object") {
            // Baked over the mesh's uv square: read anywhere else, it would repeat.
            if (m.uvScale != glm::vec2(1.0f) || m.uvRotate != 0.0f)
                throw InputError("material.uv_scale must be [1, 1] and uv_rotate 0 for height "
                                 "'solid' with height_space 'object' in technique '" +
                                 m.technique + "' (the height is baked over the mesh's uv square)");
            return;
        }
        // Baked over one tile of s: the texture's 2D slice, which is its colour at solid_space uv.
        if (!isSolidAtUv(m))
            throw InputError("material.solid_space must be 'uv' for height 'solid' in technique '" +
                             m.technique +
                             "' with height_space 'uv' (it reads the height over uv: the "
                             "texture's slice at (s, 0) is baked into an image; height_space "
                             "'object' bakes its value at the object point instead)");
        return;
    }
    if (volume && isSolidAtUv(m))
        throw InputError("material.height 'solid' with texture 'spectral3d' needs solid_space "
                         "'object' in technique '" +
                         m.technique + "' (it reads the volume at the object point)");
    if (!volume && (isSolidAtUv(m) || isBakedSolid(m)))
        throw InputError("material.height 'solid' needs solid_space 'object' and solid_eval "
                         "'analytic' (its gradient is the noise's own)");
}

int heightFieldKind(const Material& material) {
    if (heightIsImage(material)) return 0;
    const std::string& name = material.params.choice("height");
    if (name == kSolidHeight) return kSolidHeightKind;
    for (size_t i = 0; i < kHeightFunctions.size(); ++i)
        if (kHeightFunctions[i] == name) return int(i) + 1;
    throw Error("height '" + name + "' was not checked against its declaration");
}

std::string heightFieldName(const Material& material) {
    if (isBakedHeight(material)) return "solid " + material.texture;
    if (material.params.isImage("height"))
        return std::filesystem::path(material.params.choice("height")).filename().string();
    return material.params.choice("height");
}

} // namespace texel
