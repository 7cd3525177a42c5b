#include "engine/reference/noise2d.h"

#include "engine/reference/lattice_noise.h"

#include <cmath>
#include <numbers>

namespace texel::ref {
namespace {

glm::dvec2 gradient2d(uint32_t hash) {
    const double a = double(hash & 7u) * (std::numbers::pi / 4);
    // Exact at the axes (cos and sin of multiples of pi/2 are not exactly 0 in double).
    const double c = std::cos(a), s = std::sin(a);
    return {std::abs(c) < 1e-12 ? 0.0 : c, std::abs(s) < 1e-12 ? 0.0 : s};
}

} // namespace

// The 2D lattice walk (lattice_noise.h) with Perlin's corner term dot(g_c, f - c), gradient
// g_c, scaled by sqrt 2.
NoiseSample2d gradientNoise2d(glm::dvec2 p, uint32_t seed) {
    const LatticeSample<2> n = latticeNoise<2>(p, seed, [](uint32_t hash, glm::dvec2 offset) {
        const glm::dvec2 g = gradient2d(hash);
        return LatticeSample<2>{glm::dot(g, offset), g};
    });
    return {std::numbers::sqrt2 * n.value, std::numbers::sqrt2 * n.gradient};
}

} // namespace texel::ref
