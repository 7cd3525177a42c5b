#include "engine/reference/noise2d.h"

#include <cmath>
#include <numbers>

namespace texel::ref {
namespace {

double fade(double t) {
    return t * t * t * (t * (t * 6 - 15) + 10);
}
double fadeSlope(double t) {
    return 30 * t * t * (t * (t - 2) + 1);
}

glm::dvec2 gradient2d(uint32_t hash) {
    const double a = double(hash & 7u) * (std::numbers::pi / 4);
    // Exact at the axes (cos and sin of multiples of pi/2 are not exactly 0 in double).
    const double c = std::cos(a), s = std::sin(a);
    return {std::abs(c) < 1e-12 ? 0.0 : c, std::abs(s) < 1e-12 ? 0.0 : s};
}

} // namespace

NoiseSample2d gradientNoise2d(glm::dvec2 p, uint32_t seed) {
    const glm::dvec2 cell = glm::floor(p), f = p - cell;
    const glm::dvec2 s(fade(f.x), fade(f.y)), ds(fadeSlope(f.x), fadeSlope(f.y));
    NoiseSample2d n;
    for (int corner = 0; corner < 4; ++corner) {
        const glm::dvec2 c(corner & 1, corner >> 1);
        const uint32_t h =
            latticeHash(int32_t(cell.x) + int32_t(c.x), int32_t(cell.y) + int32_t(c.y), 0, seed);
        const glm::dvec2 g = gradient2d(h);
        const double linear = glm::dot(g, f - c);
        const glm::dvec2 w(c.x ? s.x : 1 - s.x, c.y ? s.y : 1 - s.y);
        const glm::dvec2 dw(c.x ? ds.x : -ds.x, c.y ? ds.y : -ds.y);
        n.value += w.x * w.y * linear;
        n.gradient += w.x * w.y * g + linear * glm::dvec2(dw.x * w.y, w.x * dw.y);
    }
    n.value *= std::numbers::sqrt2;
    n.gradient *= std::numbers::sqrt2;
    return n;
}

} // namespace texel::ref
