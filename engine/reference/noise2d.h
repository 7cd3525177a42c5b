#pragma once
// CPU reference of texel's 2D gradient noise (GPU: shaders/common/noise2d.glsl), in double.
// Perlin's improved noise (2002) in the plane: at each corner c of the unit cell holding p a
// unit gradient g_c, one of 8 directions 45 degrees apart (angle (h mod 8) * 45 degrees, h =
// latticeHash(c.x, c.y, 0, seed), noise.h's hash), and
//   n(p) = sqrt 2 * sum_c W_c(f) dot(g_c, f - c),  f = p - floor(p),
//   W_c = prod_axis (c_a ? s(f_a) : 1 - s(f_a)),  s(t) = 6t^5 - 15t^4 + 10t^3,
// in [-1, 1] (the corner sum's extreme is sqrt 2 / 2, at a cell's centre); its gradient is
// analytic (product rule). The z = 0 slice of the 3D noise is a 2D gradient noise too, but with
// the 3D set's projections as gradients (lengths 1 and sqrt 2, more along y than along x) and
// eight corners' work for four.
#include "engine/reference/noise.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace texel::ref {

struct NoiseSample2d {
    double value = 0.0;
    glm::dvec2 gradient{0.0};
};

NoiseSample2d gradientNoise2d(glm::dvec2 p, uint32_t seed);

} // namespace texel::ref
