// The mapping formulas of docs/mapping.md on dense samples: exact inverses undo the lecture's
// forward parametrizations to 1e-5 (double precision: measured ~1e-15), the lecture's own
// inverse formulas equal their documented closed forms (stereographic projections) and those
// invert as documented.
#include "engine/reference/mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace texel::ref {
namespace {

constexpr int kSamples = 400; // per axis: 160,000 points per identity
constexpr double kTolerance = 1e-5;

double wrapDistance(double a, double b) { // distance on the circle of circumference 1
    const double d = std::abs(a - b);
    return std::min(d, 1 - d);
}

TEST(MappingIdentities, CylinderExactInverse) {
    double worst = 0, worstBack = 0;
    for (int i = 0; i < kSamples; ++i)
        for (int j = 0; j <= kSamples; ++j) {
            const double u = (i + 0.5) / kSamples, v = double(j) / kSamples;
            const dvec2 uv = cylinderInverseExact(cylinderPoint(u, v));
            worst = std::max({worst, wrapDistance(uv.x, u), std::abs(uv.y - v)});
            // And the other way: C(inverse(p)) = p for points on the unit cylinder.
            const dvec3 p = cylinderPoint(u, v);
            worstBack = std::max(worstBack, glm::length(cylinderPoint(uv.x, uv.y) - p));
        }
    std::printf("[ measured ] cylinder exact: |inverse(C(u,v)) - (u,v)| <= %.3g, |C(inverse(p)) - "
                "p| <= %.3g\n",
                worst, worstBack);
    EXPECT_LT(worst, kTolerance);
    EXPECT_LT(worstBack, kTolerance);
}

TEST(MappingIdentities, SphereExactInverseOnItsHalfPeriod) {
    double worst = 0, worstBack = 0;
    for (int i = 0; i < kSamples; ++i)
        for (int j = 1; j < kSamples; ++j) { // v in (-1/4, 1/4), poles excluded (u undefined)
            const double u = (i + 0.5) / kSamples, v = -0.25 + 0.5 * j / kSamples;
            const dvec3 p = spherePoint(u, v);
            const dvec2 uv = sphereInverseExact(p);
            worst = std::max({worst, wrapDistance(uv.x, u), std::abs(uv.y - v)});
            worstBack = std::max(worstBack, glm::length(spherePoint(uv.x, uv.y) - p));
        }
    std::printf("[ measured ] sphere exact: |inverse(S(u,v)) - (u,v)| <= %.3g, |S(inverse(p)) - p| "
                "<= %.3g\n",
                worst, worstBack);
    EXPECT_LT(worst, kTolerance);
    EXPECT_LT(worstBack, kTolerance);
    // Outside the half period S is not 1-to-1: S(u, v) = S(u + 1/2, 1/2 - v).
    EXPECT_LT(glm::length(spherePoint(0.3, 0.1) - spherePoint(0.8, 0.4)), 1e-12);
}

TEST(MappingIdentities, ExactSphereTextureCoordinateIsPolarAngle) {
    // v_tex = 1/2 - 2 v = polar angle / pi: 0 at +axis, 1 at -axis.
    double worst = 0;
    for (int j = 1; j < kSamples; ++j) {
        const double theta = kPi * j / kSamples;
        const dvec3 q(std::sin(theta) * std::cos(1.0), std::sin(theta) * std::sin(1.0),
                      std::cos(theta));
        worst = std::max(worst,
                         std::abs(textureCoordinate(MapMode::Spherical, false, q).y - theta / kPi));
    }
    std::printf("[ measured ] sphere exact texture v vs polar angle / pi: %.3g\n", worst);
    EXPECT_LT(worst, kTolerance);
}

TEST(MappingIdentities, CylinderLectureIsHalfCircleStereographic) {
    double worstClosed = 0, worstBack = 0;
    int folded = 0;
    for (int i = 0; i < kSamples; ++i)
        for (int j = 0; j <= 8; ++j) {
            const double u = (i + 0.5) / kSamples, z = j / 8.0;
            const dvec3 p = cylinderPoint(u, z);
            if (std::abs(p.x) < 1e-12 || std::abs(p.y) < 1e-12)
                continue; // the slide's special cases
            const dvec2 lecture = cylinderInverseLecture(p);
            worstClosed =
                std::max(worstClosed, glm::length(lecture - cylinderLectureClosedForm(p)));
            // Stereographic from the opposite pole: it recovers (x, |y|), the point folded onto y
            // >= 0.
            const dvec3 back = upperHalfCircleFromStereo(lecture.x, lecture.y);
            worstBack = std::max(worstBack, glm::length(back - dvec3(p.x, std::abs(p.y), p.z)));
            folded += p.y < 0;
        }
    std::printf("[ measured ] cylinder lecture vs x/(1+|y|): %.3g; stereographic inverse recovers "
                "(x,|y|,z) to %.3g\n",
                worstClosed, worstBack);
    EXPECT_LT(worstClosed, kTolerance);
    EXPECT_LT(worstBack, kTolerance);
    EXPECT_GT(folded, 0);
    // The special cases as written: x = 0 gives u = y (the formula's limit there is 0).
    EXPECT_EQ(cylinderInverseLecture(dvec3(0, 1, 0.5)), dvec2(1, 0.5));
    EXPECT_EQ(cylinderInverseLecture(dvec3(-1, 0, 0.5)), dvec2(-1, 0.5));
    EXPECT_NEAR(cylinderInverseLecture(dvec3(1e-4, std::sqrt(1 - 1e-8), 0)).x, 0, 1e-4);
    // Not an inverse of C: the lecture u of C(u, v) is not u.
    EXPECT_GT(std::abs(cylinderInverseLecture(cylinderPoint(0.1, 0)).x - 0.1), 0.1);
}

TEST(MappingIdentities, SphereLectureIsStereographic) {
    double worstClosed = 0, worstBack = 0, worstRadius = 0;
    for (int i = 0; i < kSamples; ++i)
        for (int j = 1; j < kSamples; ++j) {
            const double u = (i + 0.5) / kSamples, v = -0.25 + 0.5 * j / kSamples;
            const dvec3 p = spherePoint(u, v);
            const dvec2 lecture = sphereInverseLecture(p);
            worstClosed = std::max(worstClosed, glm::length(lecture - sphereLectureClosedForm(p)));
            // Upper hemisphere: the inverse stereographic map gives p back; lower: its mirror.
            const dvec3 back = upperHemisphereFromStereo(lecture);
            worstBack = std::max(worstBack, glm::length(back - dvec3(p.x, p.y, std::abs(p.z))));
            worstRadius = std::max(worstRadius, glm::length(lecture) - 1.0); // inside the unit disc
        }
    std::printf("[ measured ] sphere lecture vs (x,y)/(1+|z|): %.3g; inverse stereographic "
                "recovers (x,y,|z|) to "
                "%.3g; max |(u,v)| - 1 = %.3g\n",
                worstClosed, worstBack, worstRadius);
    EXPECT_LT(worstClosed, kTolerance);
    EXPECT_LT(worstBack, kTolerance);
    EXPECT_LE(worstRadius, kTolerance);
    EXPECT_EQ(sphereInverseLecture(dvec3(0, 0, 1)), dvec2(0, 0));
    EXPECT_EQ(sphereInverseLecture(dvec3(0, 0, -1)), dvec2(0, 0));
    // The equator maps onto the unit circle: (x, y) / 1.
    EXPECT_NEAR(glm::length(sphereInverseLecture(dvec3(0.6, 0.8, 0))), 1.0, 1e-12);
}

TEST(MappingIdentities, FrameIsRightHandedAndLectureForZ) {
    for (dvec3 axis :
         {dvec3(0, 1, 0), dvec3(0, 0, 1), dvec3(1, 2, 3), dvec3(0, -1, 0), dvec3(-1, 0, 0)}) {
        const Frame f = makeFrame(axis, dvec3(0), 1);
        EXPECT_NEAR(glm::dot(glm::cross(f.r, f.u), f.a), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(f.r, f.u), 0.0, 1e-12);
    }
    const Frame z = makeFrame(dvec3(0, 0, 2), dvec3(0), 1);
    EXPECT_EQ(z.r, dvec3(1, 0, 0));
    EXPECT_EQ(z.u, dvec3(0, 1, 0));
    const Frame y = makeFrame(dvec3(0, 1, 0), dvec3(0, -1, 0), 2);
    EXPECT_EQ(y.point(dvec3(1, 1, 0)), dvec3(0.5, 0, 1)); // R = X, U = -Z, A = Y; centre, scale
}

TEST(MappingIdentities, PlanarAndCubeOnTheirUnitShapes) {
    // Planar along A: the (R, U) square [-1,1]^2 onto [0,1]^2, top row at +U.
    EXPECT_EQ(textureCoordinate(MapMode::Planar, false, dvec3(-1, 1, 0.3)), dvec2(0, 0));
    EXPECT_EQ(textureCoordinate(MapMode::Planar, false, dvec3(1, -1, -0.3)), dvec2(1, 1));
    // Cube: on the face x = 1 seen from +x (up z, right y), (y, z) / x = (-1/2, 1/2) is uv (1/4,
    // 1/4).
    EXPECT_EQ(textureCoordinate(MapMode::Cube, false, dvec3(2, -1, 1)), dvec2(0.25, 0.25));
    // Central projection: scaling q does not move the coordinate.
    const dvec3 q(0.3, -0.7, 0.2);
    EXPECT_LT(glm::length(textureCoordinate(MapMode::Cube, false, q) -
                          textureCoordinate(MapMode::Cube, false, 3.0 * q)),
              1e-12);
}

} // namespace
} // namespace texel::ref
