// The CPU 2D gradient noise (engine/reference/noise2d.h): its analytic gradient agrees with
// central differences, it stays in [-1, 1], it is continuous across the lattice lines, and why
// it exists beside the 3D noise's z = 0 slice: its slopes along x and y have the same spread,
// where the slice's (the 3D gradient set projected: 6 of 16 along y, 4 along x) do not.
#include "engine/reference/noise2d.h"
#include "tests/unit/reference/noise_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace texel::ref {
namespace {

// h = 1e-5: truncation h^2 |n'''| / 6, a few 1e-9; rounding ~1e-11.
TEST(Noise2d, AnalyticGradientMatchesCentralDifferences) {
    const std::vector<glm::dvec2> points = randomPoints<2>(10000, 6.0, 7);
    const double worst =
        worstCentralDifference(points, 1e-5, [](glm::dvec2 p) { return gradientNoise2d(p, 3); });
    double range = 0.0;
    for (const glm::dvec2& p : points)
        range = std::max(range, std::abs(gradientNoise2d(p, 3).value));
    std::printf("[ measured ] 2D noise, 10000 points: max |analytic - central difference| %.3g; "
                "max |n| %.3f\n",
                worst, range);
    EXPECT_LT(worst, 1e-6);
    EXPECT_LE(range, 1.0);
}

// Across a lattice line the two cells' formulas agree: points 1e-9 either side of x = k or
// y = k differ by at most the gradient bound times the step.
TEST(Noise2d, ContinuousAcrossLatticeLines) {
    double worst = 0.0;
    for (int k = -4; k <= 4; ++k)
        for (double t = -4.0; t < 4.0; t += 0.0137) {
            const double e = 1e-9;
            worst = std::max({worst,
                              std::abs(gradientNoise2d({k + e, t}, 9).value -
                                       gradientNoise2d({k - e, t}, 9).value),
                              std::abs(gradientNoise2d({t, k + e}, 9).value -
                                       gradientNoise2d({t, k - e}, 9).value)});
        }
    std::printf("[ measured ] 2D noise: max jump across lattice lines (step 2e-9) %.3g\n", worst);
    EXPECT_LT(worst, 1e-7);
}

// E[(dn/dx)^2] / E[(dn/dy)^2] over 200,000 points: 1 for an isotropic noise. The 2D noise's
// gradient set is symmetric under the 90-degree turn, so its ratio is 1 up to sampling (~1e4
// lattice cells: a percent or two); the 3D noise's z = 0 slice has more of its gradients along
// y (measured 0.907 against 1.016).
TEST(Noise2d, SlopesAreIsotropicUnlikeTheSliceOfThe3dNoise) {
    double x2 = 0, y2 = 0, sx2 = 0, sy2 = 0;
    for (const glm::dvec2& p : randomPoints<2>(200000, 50.0, 11)) {
        const NoiseSample2d n = gradientNoise2d(p, 4);
        x2 += n.gradient.x * n.gradient.x, y2 += n.gradient.y * n.gradient.y;
        const NoiseSample s = gradientNoise(glm::dvec3(p, 0.0), 4);
        sx2 += s.gradient.x * s.gradient.x, sy2 += s.gradient.y * s.gradient.y;
    }
    std::printf("[ measured ] E[(dn/dx)^2] / E[(dn/dy)^2] over 200000 points: 2D noise %.3f, "
                "z = 0 slice of the 3D noise %.3f\n",
                x2 / y2, sx2 / sy2);
    EXPECT_NEAR(x2 / y2, 1.0, 0.04);
    EXPECT_LT(sx2 / sy2, 0.95);
}

} // namespace
} // namespace texel::ref
