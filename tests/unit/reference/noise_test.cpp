// The CPU noise (engine/reference/noise.h) that the GPU's is tested against: its analytic
// gradient agrees with central differences, it is continuous across lattice cells, fBm keeps
// its range and a mean near 0, and seeds are deterministic and distinct.
#include "engine/reference/noise.h"
#include "tests/unit/reference/noise_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace texel::ref {
namespace {

using NoiseFn = NoiseSample (*)(glm::dvec3, const FbmParams&);
NoiseSample plainNoise(glm::dvec3 p, const FbmParams& params) {
    return gradientNoise(p, params.seed);
}
NoiseSample plainValueNoise(glm::dvec3 p, const FbmParams& params) {
    return valueNoise(p, params.seed);
}

// Largest |analytic - central difference| over the gradient's components, h = 1e-5: the
// difference's truncation error is h^2 |f'''| / 6 (a few 1e-9 here) plus rounding ~1e-11.
double derivativeError(NoiseFn fn, const FbmParams& params) {
    std::vector<glm::dvec3> points = randomPoints<3>(10000, 6.0, 7);
    if (fn == turbulence) // not differentiable where the noise is 0
        std::erase_if(points, [&](glm::dvec3 p) {
            return std::abs(gradientNoise(p, params.seed).value) < 1e-3;
        });
    return worstCentralDifference(points, 1e-5, [&](glm::dvec3 p) { return fn(p, params); });
}

TEST(Noise, AnalyticGradientMatchesCentralDifferences) {
    const FbmParams params{4, 2.0, 0.5, 3};
    const double noise = derivativeError(plainNoise, params);
    const double sum = derivativeError(fbm, params);
    std::printf("[ measured ] max |analytic - central difference| at 10000 points: noise %.3g, "
                "fBm (4 octaves) %.3g\n",
                noise, sum);
    EXPECT_LT(noise, 1e-6);
    EXPECT_LT(sum, 1e-5);
}

// Value noise (texture = "value-noise"): its analytic gradient against central differences, its
// values within [-1, 1] (a convex combination of the corners'), continuous across the lattice
// planes (bounded by its gradient, |dW| summed: < 3 * 1.875 = 5.6), and its corner values are
// the hash's: at a lattice point it is that corner's value exactly.
TEST(Noise, ValueNoiseGradientRangeAndContinuity) {
    const FbmParams params{1, 2.0, 0.5, 3};
    const double derivative = derivativeError(plainValueNoise, params);
    double lo = 1e9, hi = -1e9, jump = 0.0;
    std::mt19937 rng(23);
    std::uniform_int_distribution<int> cell(-5, 5), axis(0, 2);
    for (const glm::dvec3& p : randomPoints<3>(10000, 6.0, 29)) {
        const double v = valueNoise(p, 3).value;
        lo = std::min(lo, v), hi = std::max(hi, v);
        glm::dvec3 q = p, e(0.0);
        const int a = axis(rng);
        q[a] = cell(rng);
        e[a] = 1e-6;
        jump = std::max(jump, std::abs(valueNoise(q + e, 3).value - valueNoise(q - e, 3).value));
    }
    std::printf("[ measured ] value noise at 10000 points: max |analytic - central difference| "
                "%.3g; range [%.3f, %.3f]; largest difference across a lattice plane at distance "
                "2e-6: %.3g (bound 5.6 * 2e-6)\n",
                derivative, lo, hi, jump);
    EXPECT_LT(derivative, 1e-6);
    EXPECT_GE(lo, -1.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_LT(lo, -0.5); // a field, not a constant
    EXPECT_GT(hi, 0.5);
    EXPECT_LT(jump, 5.6 * 2e-6);
    const uint32_t h = latticeHash(2, -3, 4, 3);
    EXPECT_DOUBLE_EQ(valueNoise({2.0, -3.0, 4.0}, 3).value,
                     double(h >> 8) * (2.0 / 16777215.0) - 1.0);
    EXPECT_NE(valueNoise({0.5, 0.5, 0.5}, 3).value, valueNoise({0.5, 0.5, 0.5}, 4).value);
}

// Points 1e-6 either side of a lattice plane (x, y or z an integer): a jump there would be of the
// size of the noise itself (~0.5); a continuous field differs by at most |grad| * 2e-6, and
// |grad n| <= sum_c |g_c| (1 + |f - c| max|s'|) < 8 sqrt2 (1 + sqrt3 * 1.875) ~ 48.
TEST(Noise, ContinuousAcrossLatticeCells) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::uniform_int_distribution<int> cell(-5, 5), axis(0, 2);
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {
        glm::dvec3 p(u(rng), u(rng), u(rng));
        const int a = axis(rng);
        p[a] = cell(rng);
        glm::dvec3 e(0.0);
        e[a] = 1e-6;
        worst = std::max(worst,
                         std::abs(gradientNoise(p + e, 5).value - gradientNoise(p - e, 5).value));
    }
    std::printf("[ measured ] largest difference across a lattice plane at distance 2e-6: %.3g "
                "(bound 48 * 2e-6 = 9.6e-5)\n",
                worst);
    EXPECT_LT(worst, 48 * 2e-6);
}

// Improved noise lies in [-1, 1] (its extremes are near +-1 in 3D), so |fBm| <= sum gain^i; its
// mean over many cells is ~0 (gradients are symmetric) and its spread is neither 0 nor
// saturated.
TEST(Noise, FbmRangeAndMean) {
    const FbmParams params{6, 2.0, 0.5, 9};
    const double bound = fbmAmplitude(params);
    double sum = 0, squares = 0, lo = 1e9, hi = -1e9, noiseMax = 0;
    const std::vector<glm::dvec3> points = randomPoints<3>(100000, 50.0, 13);
    for (const glm::dvec3& p : points) {
        const double v = fbm(p, params).value;
        sum += v, squares += v * v, lo = std::min(lo, v), hi = std::max(hi, v);
        noiseMax = std::max(noiseMax, std::abs(gradientNoise(p, 1).value));
    }
    const double mean = sum / double(points.size());
    const double sd = std::sqrt(squares / double(points.size()) - mean * mean);
    std::printf("[ measured ] fBm 6 octaves at 100000 points: range [%.3f, %.3f] of bound "
                "+-%.3f, mean %.4f, sd %.3f; max |noise| %.3f\n",
                lo, hi, bound, mean, sd, noiseMax);
    EXPECT_LE(noiseMax, 1.0);
    EXPECT_GE(lo, -bound);
    EXPECT_LE(hi, bound);
    EXPECT_LT(std::abs(mean), 0.01);
    EXPECT_GT(sd, 0.1);
    EXPECT_LT(sd, 0.5 * bound);
}

TEST(Noise, TurbulenceIsNonNegativeAndBounded) {
    const FbmParams params{4, 2.0, 0.5, 2};
    for (const glm::dvec3& p : randomPoints<3>(10000, 20.0, 17)) {
        const double t = turbulence(p, params).value;
        ASSERT_GE(t, 0.0);
        ASSERT_LE(t, fbmAmplitude(params));
    }
}

TEST(Noise, SeedsAreDeterministicAndDistinct) {
    double differ = 0.0;
    for (const glm::dvec3& p : randomPoints<3>(1000, 10.0, 19)) {
        EXPECT_EQ(gradientNoise(p, 42).value, gradientNoise(p, 42).value);
        differ += std::abs(gradientNoise(p, 42).value - gradientNoise(p, 43).value);
    }
    EXPECT_GT(differ / 1000.0, 0.1); // the mean |difference| of two independent fields
    // Integer lattice points are zeros of gradient noise whatever the seed.
    EXPECT_EQ(gradientNoise({3.0, -2.0, 7.0}, 1).value, 0.0);
}

} // namespace
} // namespace texel::ref
