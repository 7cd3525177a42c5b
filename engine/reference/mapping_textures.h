#pragma once
// CPU reference of the function textures (GPU: shaders/common/function_textures.glsl): each
// pattern box-filtered over an axis-aligned footprint of widths w (in uv units; w -> 0 is a
// point sample), computed from the patterns' antiderivatives. Results are linear RGB.
//   checker: 8 x 8 cells per unit uv, cell (0, 0) light (sRGB 230), others alternate with
//            dark (sRGB 40): light fraction = 1/2 + 1/2 mean(s(8u)) mean(s(8v)), s = +-1 square
//            wave
//   stripes: 16 along u, sRGB (240, 210, 120) then (200, 60, 40)
//   grid:    lines 1/32 of a cell wide at the start of each of 8 cells per axis, sRGB 30 on 220
//   uv-grid: sRGB (40 + 200 u, 40 + 200 v, u < 1/2 ? 200 : 60) (u, v = fract), white lines 3/64
//            of a cell wide every 1/8, a black diagonal |u - v| < 4/512 in the cell at (0, 0)
#include <glm/glm.hpp>

#include <string>

namespace texel::ref {

double srgbByteToLinear(double byte);

// The footprint box of a pixel whose uv derivatives are dx, dy: w = |dx| + |dy| per axis.
glm::dvec2 footprintWidth(glm::dvec2 dx, glm::dvec2 dy);

// `name` is a built-in texture name (checker, stripes, grid, uv-grid, white).
glm::dvec3 functionTexture(const std::string& name, glm::dvec2 uv, glm::dvec2 width);

} // namespace texel::ref
