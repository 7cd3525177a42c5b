#pragma once
// The height field F(u, v) that every geometric-texture technique reads (bump, normal from
// height, displacement, parallax, relief): the same three material keys mean the same relief
// for all of them.
//   height        a built-in function with exact derivatives (shaders/common/height_fields.glsl)
//                 or a gray image file (black 0, white 1; a colour file's red channel)
//   height_scale  object units from h = 0 to h = 1, along the outward normal (height is up)
//   height_bias   F = height_scale * (h + height_bias)
// The field tiles like the base texture: h is read at s = uv_rotate * uv_scale * uv, one image
// (or one function period) per unit of s.
#include "engine/scene/scene.h"
#include "engine/scene/technique_params.h"

#include <vector>

namespace texel {

// height = "solid": the material's solid texture (noise, noise2d, value-noise, fbm, turbulence,
// sines as their grey value, wood's ring darkness, marble's vein ramp input, spectral3d's volume;
// engine/scene/solid_texture.h) as h.
//  - bump, embm, displacement evaluate it at the undisplaced object point with its analytic
//    gradient (procedural bump, procedural displacement): TEXEL_HEIGHT_SOLID in
//    height_fields.glsl; texture spectral3d's baked volume is read there instead, its gradient
//    by central differences (shaders/common/solid_volume.glsl).
//  - normal and the parallax family read a height over uv (parallax marches in texture space,
//    relief's quadtree needs a max-mip): it is baked once at upload into a height_resolution^2
//    image (passes/procedural/procedural_height.h) and read as a height image. height_space
//    says what is baked: "uv", the texture's 2D slice at (s, 0) over one tile of s (its colour
//    with solid_space = "uv"); "object", t(x, y, z) at the object-space point of each texel of
//    the mesh's uv square (the mesh rasterized over its uv), the surface's own solid height.
//    Texture spectral3d's volume is baked the same way, from its trilinear value at level 0.
//  - texture = "spectral" is an image already: its 1/f^beta field (with a mip chain) is the
//    height image of every technique.
inline constexpr const char* kSolidHeight = "solid";
inline constexpr int kSolidHeightKind = 4;

// height, height_scale, height_bias, in that order; height's choices include "solid".
std::vector<ParamDecl> heightFieldParams();
// height_space and height_resolution (see above), read when height = "solid": the techniques
// that bake it (normal, the parallax family) add them to heightFieldParams().
std::vector<ParamDecl> bakedHeightParams();
// The most and fewest texels per side of a baked solid height (height_resolution's range; the
// device's own limits are checked too: engine/render/device_budget.h).
inline constexpr int kMinBakedHeightSize = 16, kMaxBakedHeightSize = 16384;
// Whether `material`'s baked solid height is evaluated at the object point over the mesh's uv
// (height_space = "object"; a function height with isBakedHeight only).
bool isObjectSpaceHeight(const Material& material);
// Refuses height = "solid" unless the material's texture can be this technique's height (see
// above; InputError naming the key); nothing for other heights.
void checkSolidHeight(const Material& material);

// Whether the technique reads its height over uv only (normal, the parallax family), so a
// solid height must be baked into an image for it.
bool readsHeightOverUv(const std::string& technique);
// Whether `material`'s height is a procedural one baked into a 2D image at upload
// (height = "solid" and either a technique that reads height over uv or texture = "spectral").
bool isBakedHeight(const Material& material);
// Whether the technique reads `material`'s height from an image: a file or a baked height.
bool heightIsImage(const Material& material);
// What names the material's height image among the scene's (the derived images' keys): a
// file's full path, or the baked height's key (bakedHeightKey); "" for a function.
std::string heightImageKey(const Material& material);

// The shader's TEXEL_HEIGHT_* constant for the material's `height` (TEXEL_HEIGHT_IMAGE for a
// file or a baked height).
int heightFieldKind(const Material& material);

// "sine", ... or the image's file name, for pipeline and pass names.
std::string heightFieldName(const Material& material);

} // namespace texel
