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

bool isGreySolid(const Material& m) {
    const SolidTexture kind = solidTextureOf(m.texture);
    return kind == SolidTexture::Noise || kind == SolidTexture::Fbm ||
           kind == SolidTexture::Turbulence || kind == SolidTexture::Spectral3d ||
           kind == SolidTexture::Checker3d || kind == SolidTexture::ValueNoise ||
           kind == SolidTexture::Noise2d || kind == SolidTexture::Sines;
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
        numberParam("wood_grain_frequency", 0, 10000, 48,
                    "wood: the grain noise's lattice cells per unit across the axis (in the "
                    "frame's x and z)"),
        numberParam("wood_grain_stretch", 0.01, 10000, 16,
                    "wood: how many times longer a grain cell is along the axis than across it "
                    "(its frequency along y is wood_grain_frequency / wood_grain_stretch)"),
        numberListParam("wood_light", 1, 3, 0, 255, {{224, 176, 118}},
                        "wood: the colour between the rings (ring darkness 0), as sRGB codes "
                        "0-255, one number (a grey) or three (r, g, b); decoded to linear, where "
                        "the profile mixes it with wood_dark"),
        numberListParam("wood_dark", 1, 3, 0, 255, {{128, 72, 34}},
                        "wood: the colour of the rings' dark middle (ring darkness 1), as sRGB "
                        "codes 0-255, one number (a grey) or three (r, g, b)"),
        numberParam("marble_frequency", 0, 1000, 2,
                    "marble: veins per unit along the frame's x axis"),
        numberParam("marble_turbulence", 0, 100, 2,
                    "marble: turbulence added to the vein phase, in periods"),
        numberListParam("sines_frequencies", 3, kMaxSineTerms, -1000, 1000,
                        {{4, 0, 0, 0, 3, 0, 2, 2, 2}},
                        "sines: each term's frequency vector f_i, in periods per unit of the "
                        "solid frame (with solid_space = uv only x and y are read)"),
        numberListParam("sines_amplitudes", 1, kMaxSineTerms, -100, 100, {{0.2, 0.15, 0.1}},
                        "sines: each term's amplitude a_i, one per frequency"),
        numberListParam("sines_phases", 1, kMaxSineTerms, -1000, 1000, {{0, 1, 2}},
                        "sines: each term's phase phi_i in radians, one per frequency"),
        numberParam("sines_offset", -100, 100, 0.5,
                    "sines: the constant t_0 the sinusoids are added to (the grey level)"),
        numberParam(
            "spectral_beta", 0, 5, 2,
            "spectral, spectral3d: the exponent of the field's power spectrum 1/f^beta (0 white "
            "noise; 2 to 4 ever smoother, fractal-terrain-like fields)"),
        integerParam("spectral_size", 16, 4096, 256,
                     "spectral: texels per side of the synthesized image, a power of two (the "
                     "inverse FFT's size)"),
        imageParam("sweep_profile", MapKind::Pattern, {"checker", "stripes", "grid", "uv-grid"},
                   "sweep: the 2D profile swept: a built-in function texture (point-sampled) or "
                   "an image file (colour, repeated)"),
        choiceParam("sweep_mode", {"extrude", "revolve"},
                    "sweep: extrude, the profile at (q.x, q.z), constant along the frame's y "
                    "axis; revolve, at (length(q.xz), q.y), turned about that axis"),
        choiceParam("solid_space", {"object", "uv"},
                    "object: the texture at the object-space point (no seams); uv: at (u, v, 0) "
                    "of the mesh's uv instead, a 2D slice that shows the uv's seams (the "
                    "comparison of solid-vs-uv)"),
        choiceParam("solid_eval", {"analytic", "baked"},
                    "analytic: evaluated per fragment; baked: evaluated once per texel of a 3D "
                    "image over the object-space box [-solid_bake_extent, +solid_bake_extent]^3 "
                    "by a compute pass, then sampled trilinearly"),
        integerParam("solid_resolution", 2, 256, 64,
                     "baked: texels per side of the 3D image (RGBA, 4 channels, for wood and "
                     "marble; one grey channel for noise, noise2d, value-noise, fbm, turbulence, "
                     "sines, spectral3d and checker3d)")
            .readWhen("solid_eval", {"baked"}),
        choiceParam("solid_precision", {"half", "byte"},
                    "baked: half, 16-bit floats (2 bytes a channel; steps <= 2^-11 below 1); "
                    "byte, 8-bit UNORM (1 byte a channel, steps of 1/255, clamped to [0, 1]: "
                    "the peer's texture3d R8 volume)")
            .readWhen("solid_eval", {"baked"}),
        boolParam("solid_mips", true,
                  "baked: the volume's full 3D mip chain (2x2x2 box levels), so a minified "
                  "texture is filtered; false, level 0 only (aliases when minified)")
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
        const bool sines = d.name.starts_with("sines_");
        const bool spectral = d.name.starts_with("spectral_");
        const bool sweep = d.name.starts_with("sweep_");
        // The spectral field is an image: of the solid frame's keys it reads the seed only.
        const bool solidOnly = d.name.starts_with("solid_") && d.name != "solid_seed";
        // The 3D field reads the seed, beta and the bake's keys, not the noise's.
        const bool noiseKey = d.name == "solid_frequency" || d.name == "solid_octaves" ||
                              d.name == "solid_lacunarity" || d.name == "solid_gain";
        const bool spectral3d = kind == SolidTexture::Spectral3d;
        const bool read = kind != SolidTexture::None && (!wood || kind == SolidTexture::Wood) &&
                          (!marble || kind == SolidTexture::Marble) &&
                          (!sines || kind == SolidTexture::Sines) &&
                          (!spectral || kind == SolidTexture::Spectral ||
                           (spectral3d && d.name == "spectral_beta")) &&
                          (!sweep || kind == SolidTexture::Sweep) &&
                          (!solidOnly || kind != SolidTexture::Spectral) &&
                          (!noiseKey || !spectral3d);
        if (!read)
            throw InputError(
                "'" + prefix + "." + d.name + "' does nothing here: it is read only " +
                (wood       ? std::string("when texture is 'wood'")
                 : marble   ? std::string("when texture is 'marble'")
                 : sines    ? std::string("when texture is 'sines'")
                 : spectral ? std::string(d.name == "spectral_beta"
                                                  ? "when texture is 'spectral' or 'spectral3d'"
                                                  : "when texture is 'spectral' (spectral3d's "
                                                    "side is solid_resolution)")
                 : noiseKey && spectral3d ? std::string("by the noise textures (texture 'spectral3d' is a "
                                            "volume made from solid_seed, spectral_beta and "
                                            "solid_resolution)")
                 : sweep    ? std::string("when texture is 'sweep'")
                 : kind == SolidTexture::Spectral
                     ? std::string("by the solid textures that are functions of the point "
                                   "(texture 'spectral' is an image made from solid_seed, "
                                   "spectral_beta and spectral_size)")
                     : "for a solid texture (" + joinNames(solidTextureNames()) + ")") +
                ", and texture is '" + m.texture + "'");
    }
    if (kind == SolidTexture::None) return {};
    return solidTextureParams();
}

} // namespace texel

namespace texel {

SineTerms sineTermsOf(const Material& m) {
    const NumberList& f = m.params.numbers("sines_frequencies");
    const NumberList& a = m.params.numbers("sines_amplitudes");
    const NumberList& phi = m.params.numbers("sines_phases");
    SineTerms terms(f.items());
    for (size_t i = 0; i < terms.size(); ++i) {
        terms[i].frequency = glm::vec3(f.values[3 * i], f.values[3 * i + 1], f.values[3 * i + 2]);
        terms[i].amplitude = float(a.values.at(i));
        terms[i].phase = float(phi.values.at(i));
    }
    return terms;
}

glm::vec3 woodColorCodes(const Material& m, const std::string& key) {
    const NumberList& c = m.params.numbers(key);
    if (c.items() == 1) return glm::vec3(float(c.values[0]));
    return glm::vec3(float(c.values.at(0)), float(c.values.at(1)), float(c.values.at(2)));
}

void checkSolidParams(const Material& m, const std::string& prefix) {
    if (solidTextureOf(m.texture) == SolidTexture::Wood)
        for (const char* key : {"wood_light", "wood_dark"})
            if (m.params.numbers(key).items() == 2)
                throw InputError("'" + prefix + "." + key +
                                 "' must be one number (a grey) or three (r, g, b), got two");
    if (solidTextureOf(m.texture) == SolidTexture::Spectral) {
        const int n = m.params.integer("spectral_size");
        if ((n & (n - 1)) != 0)
            throw InputError("'" + prefix +
                             ".spectral_size' must be a power of two (the FFT's "
                             "size), got " +
                             std::to_string(n));
        if (m.filter == "sat")
            throw InputError("'" + prefix +
                             ".filter' 'sat' is not available for texture "
                             "'spectral' (its image is made on the GPU, without a SAT)");
        return;
    }
    if (solidTextureOf(m.texture) == SolidTexture::Spectral3d) {
        if (!isBakedSolid(m))
            throw InputError("'" + prefix +
                             ".solid_eval' must be 'baked' for texture 'spectral3d' (a volume "
                             "made by a 3D FFT at upload), got '" +
                             m.params.choice("solid_eval") + "'");
        const int n = m.params.integer("solid_resolution");
        if ((n & (n - 1)) != 0)
            throw InputError("'" + prefix +
                             ".solid_resolution' must be a power of two for texture "
                             "'spectral3d' (the FFT's size), got " +
                             std::to_string(n));
        return;
    }
    if (solidTextureOf(m.texture) == SolidTexture::Sweep && isBakedSolid(m))
        throw InputError("'" + prefix +
                         ".solid_eval' 'baked' is not available for texture 'sweep' (its "
                         "profile is sampled per fragment: use 'analytic')");
    if (solidTextureOf(m.texture) != SolidTexture::Sines) return;
    const size_t n = m.params.numbers("sines_frequencies").items();
    for (const char* key : {"sines_amplitudes", "sines_phases"}) {
        const size_t k = m.params.numbers(key).items();
        if (k != n)
            throw InputError("'" + prefix + "." + key + "' must have one item per frequency (" +
                             std::to_string(n) + " in sines_frequencies), got " +
                             std::to_string(k));
    }
}

} // namespace texel
