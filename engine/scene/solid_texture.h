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
//                            (1/2 - 1/2 cos 2 pi r)^wood_sharpness plus wood_grain times a noise
//                            stretched along the axis
//   marble                   sin(2 pi (marble_frequency q.x + marble_turbulence
//                            turbulence(solid_frequency q) / A)) through a white-to-vein ramp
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
enum class SolidTexture : int { None = 0, Noise, Fbm, Turbulence, Wood, Marble };
SolidTexture solidTextureOf(const std::string& texture);

// Solid frame -> object space: translate * rotateZ * rotateY * rotateX * scale of the
// material's solid_translate, solid_rotate (degrees), solid_scale.
glm::mat4 solidFrameToObject(const Material& material);

// The draw image (GpuDraw::images) holding a baked solid texture.
inline constexpr const char* kSolidVolumeImage = "solid_volume";
// Whether the material is a solid texture with solid_space = "uv" (after checkTechniques).
bool isSolidAtUv(const Material& material);
// Whether the material is a solid texture with solid_eval = "baked" (after checkTechniques).
bool isBakedSolid(const Material& material);

// solid_* (every solid texture), wood_*, marble_*: docs/scene.md's "solid" rows.
const std::vector<ParamDecl>& solidTextureParams();

// The declarations `material` is checked against besides its technique's: solidTextureParams()
// for a solid texture, none otherwise. InputError naming the key when the scene gave a solid
// parameter that this texture does not read (a wood_* key on marble, any on an image).
std::vector<ParamDecl> solidParamsFor(const Material& material, const std::string& prefix);

} // namespace texel
