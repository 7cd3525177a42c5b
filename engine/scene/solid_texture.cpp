#include "engine/scene/solid_texture.h"

#include "engine/core/error.h"
#include "engine/scene/toml_reader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace texel {

SolidTexture solidTextureOf(const std::string& texture) {
    const auto& names = solidTextureNames();
    const auto it = std::find(names.begin(), names.end(), texture);
    return it == names.end() ? SolidTexture::None : SolidTexture(int(it - names.begin()) + 1);
}

bool isSolidAtUv(const Material& m) {
    return isSolidTexture(m.texture) && m.params.choice("solid_space") == "uv";
}

bool isBakedSolid(const Material& m) {
    return isSolidTexture(m.texture) && m.params.choice("solid_eval") == "baked";
}

glm::mat4 solidFrameToObject(const Material& m) {
    glm::mat4 t = glm::translate(glm::mat4(1.0f), m.solidTranslate);
    t = glm::rotate(t, glm::radians(m.solidRotate.z), glm::vec3(0, 0, 1));
    t = glm::rotate(t, glm::radians(m.solidRotate.y), glm::vec3(0, 1, 0));
    t = glm::rotate(t, glm::radians(m.solidRotate.x), glm::vec3(1, 0, 0));
    return glm::scale(t, m.solidScale);
}

const std::vector<ParamDecl>& solidTextureParams() {
    static const std::vector<ParamDecl> decls = {
        integerParam("solid_seed", 0, 65535, 0,
                     "the noise's seed: one seed gives the same field on every run, another "
                     "seed another field"),
        numberParam("solid_frequency", 0.001, 1000, 2,
                    "noise lattice cells per unit of the solid frame"),
        integerParam("solid_octaves", 1, 16, 4, "fBm and turbulence: octaves summed"),
        numberParam("solid_lacunarity", 1, 8, 2,
                    "fBm and turbulence: frequency ratio of one octave to the next"),
        numberParam("solid_gain", 0, 1, 0.5,
                    "fBm and turbulence: amplitude ratio of one octave to the next"),
        numberParam("wood_rings", 0, 1000, 8,
                    "wood: rings per unit of distance from the frame's y axis"),
        numberParam("wood_turbulence", 0, 100, 0.5,
                    "wood: fBm added to the ring coordinate, in rings"),
        numberParam("wood_sharpness", 1, 64, 2,
                    "wood: exponent of the ring profile (1/2 - 1/2 cos 2 pi r)^k; larger is "
                    "thinner dark rings"),
        numberParam("wood_grain", 0, 1, 0.15,
                    "wood: amplitude of the fine grain, a noise stretched along the axis"),
        numberParam("marble_frequency", 0, 1000, 2,
                    "marble: veins per unit along the frame's x axis"),
        numberParam("marble_turbulence", 0, 100, 2,
                    "marble: turbulence added to the vein phase, in periods"),
        choiceParam("solid_space", {"object", "uv"},
                    "object: the texture at the object-space point (no seams); uv: at (u, v, 0) "
                    "of the mesh's uv instead, a 2D slice that shows the uv's seams (the "
                    "comparison of solid-vs-uv)"),
        choiceParam("solid_eval", {"analytic", "baked"},
                    "analytic: evaluated per fragment; baked: evaluated once per texel of a 3D "
                    "image over the object-space box [-solid_bake_extent, +solid_bake_extent]^3 "
                    "by a compute pass, then sampled trilinearly"),
        integerParam("solid_resolution", 2, 256, 64,
                     "baked: texels per side of the 3D image (RGBA16F, 8 bytes a texel)")
            .readWhen("solid_eval", {"baked"}),
        numberParam("solid_bake_extent", 1e-3, 1e6, 1,
                    "baked: half the side of the object-space cube the image covers (the "
                    "built-in shapes fit in 1)")
            .readWhen("solid_eval", {"baked"}),
    };
    return decls;
}

std::vector<ParamDecl> solidParamsFor(const Material& m, const std::string& prefix) {
    const SolidTexture kind = solidTextureOf(m.texture);
    for (const ParamDecl& d : solidTextureParams()) {
        if (!m.params.given(d.name)) continue;
        const bool wood = d.name.starts_with("wood_"), marble = d.name.starts_with("marble_");
        const bool read = kind != SolidTexture::None && (!wood || kind == SolidTexture::Wood) &&
                          (!marble || kind == SolidTexture::Marble);
        if (!read)
            throw InputError(
                "'" + prefix + "." + d.name + "' does nothing here: it is read only " +
                (wood     ? std::string("when texture is 'wood'")
                 : marble ? std::string("when texture is 'marble'")
                          : "for a solid texture (" + joinNames(solidTextureNames()) + ")") +
                ", and texture is '" + m.texture + "'");
    }
    if (kind == SolidTexture::None) return {};
    return solidTextureParams();
}

} // namespace texel
