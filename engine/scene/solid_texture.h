#pragma once
// Solid (3D) textures (the lecture's "三维纹理域的映射": every point (x, y, z) of the object has
// a value t(x, y, z); mapping only moves the object into the texture's frame). A material whose
// `texture` is one of solidTextureNames() is coloured per fragment at its object-space point q
// in the solid frame (Material::solidTranslate/Rotate/Scale), in every technique through the
// material module (shaders/common/solid_textures.glsl; CPU twin engine/reference/solid_textures.h):
//   noise, fbm, turbulence   grey 0.5 + 0.5 n, 0.5 + 0.5 fBm / A, turbulence / A (A = sum gain^i)
//                            of the noise at solid_frequency * q
//   wood                     rings about the frame's y axis: r = wood_rings |q.xz| +
//                            wood_turbulence fBm(solid_frequency q); ring darkness
//                            d = (1/2 - 1/2 cos 2 pi r)^wood_sharpness plus wood_grain times a
//                            noise at (g q.x, g q.y / wood_grain_stretch, g q.z), g =
//                            wood_grain_frequency (stretched along the axis), clamped to [0, 1];
//                            colour mix(wood_light, wood_dark, d) in linear RGB (the two keys
//                            are sRGB codes 0-255)
//   marble                   sin(2 pi (marble_frequency q.x + marble_turbulence
//                            turbulence(solid_frequency q) / A)) through a white-to-vein ramp
//   sines                    grey t(q) = sines_offset + sum_i a_i sin(2 pi f_i . q + phi_i):
//                            Gardner's (1985) Fourier synthesis, a sum of up to kMaxSines
//                            sinusoids with chosen frequency vectors f_i (sines_frequencies),
//                            amplitudes a_i and phases phi_i in radians (sines_amplitudes,
//                            sines_phases: one item per frequency). With solid_space = "uv" it is
//                            the 2D texture t(u, v, 0). Baked (solid_eval = "baked"), its
//                            volume holds t in one grey channel (half floats keep t outside
//                            [0, 1]; solid_precision = "byte" clamps it there).
//   spectral                 not a function of q but a 2D image: a 1/f^spectral_beta random
//                            field of spectral_size^2 texels, grey, centred on 1/2, made once at
//                            upload by an inverse FFT of random phases from solid_seed
//                            (passes/procedural/spectral_field.h), then mapped and filtered as
//                            an image texture (mapping, filter, uv_* apply; periodic, so it
//                            tiles). Of the solid_* keys it reads solid_seed only.
//   sweep                    a 2D profile P(s) swept into 3D through the solid frame
//                            (the lecture's first way to make a solid texture): extruded along
//                            the frame's y axis, t(q) = P(q.x, q.z), or revolved about it,
//                            t(q) = P(|q.xz|, q.y) (sweep_mode). P is sweep_profile: a built-in
//                            function texture point-sampled, or an image file (sRGB colour,
//                            repeat, filtered by the sampler at its implicit level of detail).
//                            Analytic only (no solid_eval = "baked").
//   spectral3d               a 1/f^spectral_beta random field in 3D: a solid_resolution^3
//                            volume made once at upload by an inverse 3D FFT of random phases
//                            from solid_seed (passes/procedural/spectral_field.h), over the
//                            object-space cube of solid_bake_extent, sampled as a baked solid
//                            texture (solid_eval must be "baked"; solid_resolution a power of
//                            two). Of the noise keys it reads none.
//   value-noise              grey 0.5 + 0.5 v of value noise at solid_frequency * q: a random
//                            value in [-1, 1] at each lattice corner (from the same hash as the
//                            gradient noise's), interpolated by Perlin's quintic fade, with its
//                            analytic gradient (so a procedural height too)
//   noise2d                  grey 0.5 + 0.5 n of the true 2D gradient noise (noise2d.glsl: four
//                            corners, 8 unit gradients 45 degrees apart) at solid_frequency *
//                            (q.x, q.y): with solid_space = "uv" a 2D texture over uv, at the
//                            object point the same noise extruded along the frame's z axis;
//                            with its analytic gradient (a procedural height too)
//   checker3d                a 3D checkerboard, the lecture's "checker3d": cubes of side
//                            1 / solid_frequency in the solid frame, light where floor(f q.x) +
//                            floor(f q.y) + floor(f q.z) is even (the cell at the frame's origin),
//                            in the 2D checker's two greys. Point-sampled; piecewise constant, so
//                            it is no height (height = "solid" refuses it).
// solid_eval = "baked" evaluates the same function once per texel of a 3D image over an
// object-space cube (passes/procedural/solid_volume.h), bound as the module's sampler3D.
// Their parameters are declared once here (solidTextureParams) and checked for every technique
// (checkTechniques appends them when the texture is solid).
#include "engine/scene/scene.h"
#include "engine/scene/technique_params.h"

#include <string>
#include <vector>

namespace texel {

// shaders/common/solid_textures.glsl's TEXEL_SOLID_* values (0: not a solid texture).
// Spectral is not one: a 2D image made at upload, mapped like an image (see above).
enum class SolidTexture : int {
    None = 0,
    Noise,
    Fbm,
    Turbulence,
    Wood,
    Marble,
    Sines,
    Spectral,
    Sweep,
    Spectral3d,
    Checker3d,
    ValueNoise,
    Noise2d
};
SolidTexture solidTextureOf(const std::string& texture);

// Solid frame -> object space: translate * rotateZ * rotateY * rotateX * scale of the
// material's solid_translate, solid_rotate (degrees), solid_scale.
glm::mat4 solidFrameToObject(const Material& material);

// The most terms a "sines" texture sums (MappingUniforms' arrays).
inline constexpr int kMaxSineTerms = 16;

// The draw image (GpuDraw::images) holding a baked solid texture.
inline constexpr const char* kSolidVolumeImage = "solid_volume";
// The draw image holding texture = "spectral"'s field (passes/procedural/spectral_field.h),
// bound as the base texture.
inline constexpr const char* kSpectralFieldImage = "spectral_field";
// The sweep's profile image parameter (an image file's upload, GpuDraw::images), bound as the
// base texture.
inline constexpr const char* kSweepProfileImage = "sweep_profile";
// Whether the material is a solid texture with solid_space = "uv" (after checkTechniques).
bool isSolidAtUv(const Material& material);
// Whether the material is a solid texture with solid_eval = "baked" (after checkTechniques).
bool isBakedSolid(const Material& material);
// Whether the solid texture is grey (noise, noise2d, value-noise, fbm, turbulence, sines,
// spectral3d, checker3d: r = g = b), so its
// baked volume holds one channel (passes/procedural/solid_volume.h).
bool isGreySolid(const Material& material);

// One term of a "sines" texture: a sin(2 pi f . q + phase).
struct SineTerm {
    glm::vec3 frequency{0.0f};
    float amplitude = 0.0f, phase = 0.0f;
};
using SineTerms = std::vector<SineTerm>;
// The material's terms (after checkTechniques; texture = "sines").
SineTerms sineTermsOf(const Material& material);

// wood_light or wood_dark (`key`) as sRGB codes 0-255, a grey's one number in all three
// (after checkTechniques; texture = "wood").
glm::vec3 woodColorCodes(const Material& material, const std::string& key);

// solid_* (every solid texture), wood_*, marble_*, sines_*: docs/scene.md's "solid" rows.
const std::vector<ParamDecl>& solidTextureParams();

// The declarations `material` is checked against besides its technique's: solidTextureParams()
// for a solid texture, none otherwise. InputError naming the key when the scene gave a solid
// parameter that this texture does not read (a wood_* key on marble, any on an image).
std::vector<ParamDecl> solidParamsFor(const Material& material, const std::string& prefix);

// What the declarations alone cannot say, after TechniqueParams::check: a "sines" texture's
// sines_amplitudes and sines_phases have one item per frequency.
// InputError naming the key.
void checkSolidParams(const Material& material, const std::string& prefix);

} // namespace texel
