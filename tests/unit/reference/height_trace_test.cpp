// The ray-heightfield reference (engine/reference/height_trace.h) on cases with known answers:
// a flat field (the hit is the ray-plane intersection), a ridge thinner than any coarse march
// step (found), a hit that lies on the surface to within round-off, and self-shadowing of a step.
#include "engine/reference/height_trace.h"

#include <gtest/gtest.h>

namespace texel::ref {
namespace {

HeightSurface planeOf(HeightFunction h, double scale, double bias = 0.0) {
    HeightSurface s;
    s.h = std::move(h);
    s.scale = scale;
    s.bias = bias;
    s.sFromXZ = [](glm::dvec2 xz) { return xz * 0.5 + 0.5; }; // the plane's [-1, 1] -> [0, 1]
    return s;
}

TEST(HeightTrace, FlatFieldHitsItsPlane) {
    const HeightSurface s = planeOf([](glm::dvec2) { return 0.25; }, 0.2, -0.5);
    const glm::dvec3 o(0.1, 2.0, -0.3), d = glm::normalize(glm::dvec3(0.4, -1.0, 0.2));
    const std::optional<HeightHit> hit = traceHeight(s, o, d);
    ASSERT_TRUE(hit);
    const double y = 0.2 * (0.25 - 0.5);
    EXPECT_NEAR(hit->position.y, y, 1e-12);
    EXPECT_NEAR(hit->t, (y - o.y) / d.y, 1e-11);
}

TEST(HeightTrace, FindsRidgeThinnerThanCoarseSteps) {
    // A ridge 1/200 of a tile wide at s.x = 0.6, full height; a grazing ray crossing it just
    // below its top must stop on it, not on the floor behind.
    HeightSurface s =
        planeOf([](glm::dvec2 p) { return std::abs(p.x - 0.6) < 0.0025 ? 1.0 : 0.0; }, 0.1);
    s.featureS = 1.0 / 400.0;
    const glm::dvec3 o(-1.0, 0.15, 0.0), d = glm::normalize(glm::dvec3(1.0, -0.06, 0.0));
    const std::optional<HeightHit> hit = traceHeight(s, o, d);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->s.x, 0.6 - 0.0025, 1e-9);
}

TEST(HeightTrace, HitLiesOnTheSurface) {
    const HeightSurface s = planeOf(builtinHeight("sine"), 0.15);
    for (double a = -0.8; a <= 0.8; a += 0.1) {
        const glm::dvec3 o(a, 1.0, 0.3 * a), d = glm::normalize(glm::dvec3(0.9, -0.35, 0.1));
        const std::optional<HeightHit> hit = traceHeight(s, o, d);
        ASSERT_TRUE(hit);
        EXPECT_NEAR(hit->position.y, s.at({hit->position.x, hit->position.z}), 1e-12);
        // Nothing above it on the way in: every earlier point is above the surface.
        for (double t = 0; t < hit->t; t += hit->t / 500) {
            const glm::dvec3 p = o + t * d;
            EXPECT_GT(p.y, s.at({p.x, p.z}) - 1e-12);
        }
    }
}

TEST(HeightTrace, StepShadowsTheFloorBehindIt) {
    // A wall of full height at s.x in [0.5, 0.6]; light from +x, 45 degrees up.
    const HeightSurface s =
        planeOf([](glm::dvec2 p) { return p.x >= 0.5 && p.x <= 0.6 ? 1.0 : 0.0; }, 0.1);
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
    // The floor at x = -0.05 (s = 0.475) is 0.05 in x before the wall (which starts at x = 0):
    // the ray rises 0.05 there, below the wall's 0.1: shadowed. At x = -0.15 it clears it.
    EXPECT_TRUE(heightOccluded(s, {-0.05, 0.0, 0.0}, toLight));
    EXPECT_FALSE(heightOccluded(s, {-0.15, 0.0, 0.0}, toLight));
    // The wall's top is lit.
    EXPECT_FALSE(heightOccluded(s, {0.1, 0.1, 0.0}, toLight));
}

TEST(HeightTrace, BilinearImageIsExactAtTexelCentresAndWraps) {
    const HeightFunction h = bilinearHeight({0.0f, 1.0f, 0.5f, 0.25f}, 2, 2);
    EXPECT_DOUBLE_EQ(h({0.25, 0.25}), 0.0);
    EXPECT_DOUBLE_EQ(h({0.75, 0.25}), 1.0);
    EXPECT_DOUBLE_EQ(h({0.25, 0.75}), 0.5);
    EXPECT_DOUBLE_EQ(h({0.5, 0.25}), 0.5);
    // s.x = 0 is halfway between texel 1 (wrapped) and texel 0.
    EXPECT_DOUBLE_EQ(h({0.0, 0.25}), 0.5);
    EXPECT_DOUBLE_EQ(h({1.25, -0.75}), 0.0);
}

} // namespace
} // namespace texel::ref
