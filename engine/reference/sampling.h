#pragma once
// CPU reference of Vulkan texture filtering (Vulkan spec, "Texel Filtering" and "Wrapping
// Operation"), computed exactly in float without the GPU's limited sub-texel precision
// (subTexelPrecisionBits, typically 8): compare GPU results with a tolerance of ~1/256 of the
// texel difference.
//   Unnormalized coordinates: u = s * width, v = t * height.
//   Nearest:  i = floor(u), j = floor(v).
//   Linear:   i0 = floor(u - 0.5), i1 = i0 + 1, alpha = frac(u - 0.5) (same for j, beta),
//             result = lerp(lerp(T[i0,j0], T[i1,j0], alpha), lerp(T[i0,j1], T[i1,j1], alpha),
//             beta).
// Wrapping is applied to the integer texel coordinates i, j (not to s, t).
// Images must be linear (see requireLinearImage); texels read as in fetchTexel.
#include "engine/core/image_data.h"

#include <glm/glm.hpp>

namespace texel {

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

// The texel index a wrap mode maps integer coordinate i to, for an axis of `size` texels.
//   Repeat: i mod size.  ClampToEdge: clamp(i, 0, size-1).
//   MirroredRepeat: (size-1) - mirror((i mod 2 size) - size), mirror(n) = n >= 0 ? n : -(1+n).
int wrapCoordinate(int i, int size, Wrap wrap);

glm::vec4 sampleNearest(const ImageData& linearImage, glm::vec2 uv, Wrap wrap = Wrap::Repeat);
glm::vec4 sampleBilinear(const ImageData& linearImage, glm::vec2 uv, Wrap wrap = Wrap::Repeat);

} // namespace texel
