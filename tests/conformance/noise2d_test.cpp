// shaders/common/noise2d.glsl (the true 2D gradient noise) on lavapipe against the CPU reference
// (engine/reference/noise2d.h, in double, its gradients from angles rather than the shader's
// selects): value and analytic gradient at 12,000 points; the GPU's gradient against central
// differences of its own values; one seed the same bits twice, another seed another field.
#include "engine/reference/noise2d.h"
#include "shaders/test/noise2d_points.comp.h"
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

class Noise2d : public GpuTest {};

// noise2d_points.comp at `points` (xy): per point vec4(value, gradient, 0).
std::vector<glm::vec4> evaluateOnGpu(Context& ctx, Allocator& allocator,
                                     const std::vector<glm::vec4>& points, uint32_t seed) {
    return evaluatePointsOnGpu(ctx, allocator, "noise2d", spirvOf(spv_test_noise2d_points_comp),
                               points, 1, glm::ivec4(int(points.size()), int(seed), 0, 0));
}

std::vector<glm::vec4> randomPoints(size_t n, uint32_t seed) {
    return randomNoisePoints(n, 2, seed);
}

// float against double: f = p - floor(p) loses ~1e-6 at |p| = 8 (as the 3D noise's test).
TEST_F(Noise2d, GpuMatchesCpuReference) {
    const uint32_t seed = 1234;
    const std::vector<glm::vec4> points = randomPoints(12000, 1);
    const std::vector<glm::vec4> gpu = evaluateOnGpu(ctx(), allocator(), points, seed);
    double value = 0, gradient = 0, range = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const ref::NoiseSample2d cpu = ref::gradientNoise2d(glm::dvec2(points[i]), seed);
        value = std::max(value, std::abs(double(gpu[i].x) - cpu.value));
        gradient = std::max(gradient, glm::length(glm::dvec2(gpu[i].y, gpu[i].z) - cpu.gradient));
        range = std::max(range, std::abs(cpu.value));
    }
    std::printf("[ measured ] 2D gradient noise, 12000 points: max |GPU - CPU| value %.3g, "
                "gradient %.3g; max |n| %.3f\n",
                value, gradient, range);
    EXPECT_LT(value, 1e-5);
    EXPECT_LT(gradient, 5e-5);
    EXPECT_LE(range, 1.0);
    EXPECT_GT(range, 0.6); // it uses its range
}

// The GPU's analytic gradient against central differences of its own values, h = 2^-8:
// truncation h^2 |n'''| / 6 plus float rounding 2e-6 / h.
TEST_F(Noise2d, GpuGradientMatchesCentralDifferences) {
    const float h = 1.0f / 256.0f;
    const std::vector<glm::vec4> centres = randomPoints(3000, 2);
    const std::vector<glm::vec4> gpu =
        evaluateOnGpu(ctx(), allocator(), centralDifferencePoints(centres, 2, h), 77);
    const double worst = worstCentralDifference(gpu, centres.size(), 2, h, 1, 0);
    std::printf("[ measured ] 2D noise: GPU analytic gradient vs central differences (h = "
                "1/256), 3000 points: max %.3g\n",
                worst);
    EXPECT_LT(worst, 2e-3);
}

TEST_F(Noise2d, SameSeedSameBitsOtherSeedOtherField) {
    const std::vector<glm::vec4> points = randomPoints(4096, 3);
    const std::vector<glm::vec4> first = evaluateOnGpu(ctx(), allocator(), points, 5);
    const std::vector<glm::vec4> again = evaluateOnGpu(ctx(), allocator(), points, 5);
    const std::vector<glm::vec4> other = evaluateOnGpu(ctx(), allocator(), points, 6);
    EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(glm::vec4)), 0);
    double differ = 0;
    for (size_t i = 0; i < points.size(); ++i)
        differ += std::abs(first[i].x - other[i].x);
    std::printf("[ measured ] mean |n2(seed 5) - n2(seed 6)| over 4096 points: %.3f\n",
                differ / double(points.size()));
    EXPECT_GT(differ / double(points.size()), 0.1);
}

} // namespace
} // namespace texel::test
