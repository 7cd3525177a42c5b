#pragma once
// What the CPU noise tests (noise_test in 3D, noise2d_test in 2D) share: random points and the
// check of an analytic gradient against central differences.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace texel::ref {

// n points uniform in [-extent, extent]^N.
template <int N>
std::vector<glm::vec<N, double>> randomPoints(size_t n, double extent, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<glm::vec<N, double>> points(n);
    for (glm::vec<N, double>& p : points)
        for (int a = 0; a < N; ++a)
            p[a] = u(rng);
    return points;
}

// The largest |analytic - central difference (n(p + h e_a) - n(p - h e_a)) / 2h| over the
// gradient's components at `points`; `noise(p)` returns a sample with .value and .gradient.
template <int N, class Noise>
double worstCentralDifference(const std::vector<glm::vec<N, double>>& points, double h,
                              Noise noise) {
    double worst = 0.0;
    for (const glm::vec<N, double>& p : points) {
        const auto n = noise(p);
        for (int a = 0; a < N; ++a) {
            glm::vec<N, double> e(0.0);
            e[a] = h;
            const double central = (noise(p + e).value - noise(p - e).value) / (2 * h);
            worst = std::max(worst, std::abs(central - n.gradient[a]));
        }
    }
    return worst;
}

} // namespace texel::ref
