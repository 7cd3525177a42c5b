// shaders/common/noise.glsl on lavapipe against the CPU reference (engine/reference/noise.h, in
// double): gradient noise, fBm, turbulence and value noise with their analytic gradients at
// 12,000 points, the GPU's gradient against central differences of its own values, and the same
// seed giving the same bits in two runs while another seed gives another field.
#include "engine/reference/noise.h"
#include "shaders/test/noise_points.comp.h"
#include "tests/conformance/noise_points.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace texel::test {
namespace {

class Noise : public GpuTest {};

struct Push {
    glm::ivec4 counts; // points, octaves, seed
    glm::vec4 octave;  // lacunarity, gain
};

// Results per point of noise_points.comp: noise, fBm, turbulence, value noise.
constexpr size_t kPer = 4;

// noise_points.comp at `points`: per point noise, fBm, turbulence, value noise as (value,
// gradient).
std::vector<glm::vec4> evaluateOnGpu(Context& ctx, Allocator& allocator,
                                     const std::vector<glm::vec4>& points,
                                     const ref::FbmParams& params) {
    const Push push{{int(points.size()), params.octaves, int(params.seed), 0},
                    {float(params.lacunarity), float(params.gain), 0, 0}};
    return evaluatePointsOnGpu(ctx, allocator, "noise", spirvOf(spv_test_noise_points_comp), points,
                               kPer, push);
}

std::vector<glm::vec4> randomPoints(size_t n, uint32_t seed) {
    return randomNoisePoints(n, 3, seed);
}

struct Error {
    double value = 0, gradient = 0;
};

TEST_F(Noise, GpuMatchesCpuReference) {
    const ref::FbmParams params{4, 2.0, 0.5, 1234};
    const std::vector<glm::vec4> points = randomPoints(12000, 1);
    const std::vector<glm::vec4> gpu = evaluateOnGpu(ctx(), allocator(), points, params);
    Error errors[kPer];
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3 p(points[i]);
        const ref::NoiseSample cpu[kPer] = {ref::gradientNoise(p, params.seed), ref::fbm(p, params),
                                            ref::turbulence(p, params),
                                            ref::valueNoise(p, params.seed)};
        for (size_t f = 0; f < kPer; ++f) {
            const glm::dvec4 g(gpu[kPer * i + f]);
            errors[f].value = std::max(errors[f].value, std::abs(g.x - cpu[f].value));
            errors[f].gradient = std::max(errors[f].gradient,
                                          glm::length(glm::dvec3(g.y, g.z, g.w) - cpu[f].gradient));
        }
    }
    const char* names[kPer] = {"noise", "fBm (4 octaves)", "turbulence (4 octaves)", "value noise"};
    for (size_t f = 0; f < kPer; ++f)
        std::printf("[ measured ] %s, 12000 points: max |GPU - CPU| value %.3g, gradient %.3g\n",
                    names[f], errors[f].value, errors[f].gradient);
    // float against double: f = p - floor(p) loses ~1e-6 at |p| = 8, the top octave works at
    // 8x that; gradients carry the extra factor of the octave's frequency.
    // Measured ~1e-6 for values, ~4e-6 for gradients.
    for (size_t f = 0; f < kPer; ++f) {
        EXPECT_LT(errors[f].value, 1e-5) << names[f];
        EXPECT_LT(errors[f].gradient, 5e-5) << names[f];
    }
}

// The GPU's analytic gradient against central differences of the GPU's own values, h = 2^-8 (a
// step float represents exactly at these magnitudes): truncation h^2 |n'''| / 6 with |n'''| up
// to a few hundred for the top octave, plus float rounding of the values, 2e-6 / h.
TEST_F(Noise, GpuGradientMatchesCentralDifferences) {
    const ref::FbmParams params{4, 2.0, 0.5, 77};
    const float h = 1.0f / 256.0f;
    const std::vector<glm::vec4> centres = randomPoints(2000, 2);
    const std::vector<glm::vec4> gpu =
        evaluateOnGpu(ctx(), allocator(), centralDifferencePoints(centres, 3, h), params);
    double worst[3];
    const size_t functions[3] = {0, 1, 3}; // noise, fBm, value noise
    for (int k = 0; k < 3; ++k)
        worst[k] = worstCentralDifference(gpu, centres.size(), 3, h, kPer, functions[k]);
    std::printf("[ measured ] GPU analytic gradient vs central differences (h = 1/256), 2000 "
                "points: noise %.3g, fBm (4 octaves) %.3g, value noise %.3g\n",
                worst[0], worst[1], worst[2]);
    EXPECT_LT(worst[0], 2e-3);
    EXPECT_LT(worst[1], 5e-2);
    EXPECT_LT(worst[2], 2e-3);
}

TEST_F(Noise, SameSeedSameBitsOtherSeedOtherField) {
    const std::vector<glm::vec4> points = randomPoints(4096, 3);
    const ref::FbmParams a{4, 2.0, 0.5, 5}, b{4, 2.0, 0.5, 6};
    const std::vector<glm::vec4> first = evaluateOnGpu(ctx(), allocator(), points, a);
    const std::vector<glm::vec4> again = evaluateOnGpu(ctx(), allocator(), points, a);
    const std::vector<glm::vec4> other = evaluateOnGpu(ctx(), allocator(), points, b);
    EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(glm::vec4)), 0);
    double differ = 0;
    for (size_t i = 0; i < points.size(); ++i)
        differ += std::abs(first[kPer * i + 1].x - other[kPer * i + 1].x);
    std::printf("[ measured ] mean |fBm(seed 5) - fBm(seed 6)| over 4096 points: %.3f\n",
                differ / double(points.size()));
    EXPECT_GT(differ / double(points.size()), 0.1);
}

} // namespace
} // namespace texel::test
