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

// height = "solid" (bump and displacement: heightFieldParamsWithSolid): the material's solid
// texture (noise, fbm, turbulence as their grey value, wood's ring darkness, marble's vein ramp
// input; engine/scene/solid_texture.h) is h at the undisplaced object point, with its analytic
// gradient: procedural bump, procedural displacement. TEXEL_HEIGHT_SOLID in height_fields.glsl.
inline constexpr const char* kSolidHeight = "solid";
inline constexpr int kSolidHeightKind = 4;

// height, height_scale, height_bias, in that order.
std::vector<ParamDecl> heightFieldParams();
// The same with "solid" among height's choices, for the techniques that evaluate it per point.
std::vector<ParamDecl> heightFieldParamsWithSolid();
// Refuses height = "solid" unless the material's texture is a solid texture evaluated
// analytically at the object point (InputError naming the key); nothing for other heights.
void checkSolidHeight(const Material& material);

// The shader's TEXEL_HEIGHT_* constant for the material's `height` (TEXEL_HEIGHT_IMAGE for a
// file).
int heightFieldKind(const Material& material);

// "sine", ... or the image's file name, for pipeline and pass names.
std::string heightFieldName(const Material& material);

} // namespace texel
