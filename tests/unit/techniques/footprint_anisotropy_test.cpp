// The per-view bound on a planar draw's footprint anisotropy (passes/material/footprint_anisotropy.h)
// against brute force: for random cameras, plane transforms, uv transforms, texture sizes and
// resolutions, every pixel whose centre sees the plane inside its bounds, its ratio
// sigma_max / sigma_min of d(texel) / d(pixel) from the Jacobian at the centre and from the
// differences across its 2x2 quad (what the GPU's derivatives are). The bound may be loose, never
// below the Jacobian's ratio anywhere; the quad differences are printed against it. And the
// planes the bound is for: the plane shape is one, a sphere and a folded uv are not.
#include "engine/mesh/planar_uv.h"
#include "engine/mesh/shapes.h"
#include "engine/render/view_camera.h"
#include "passes/material/footprint_anisotropy.h"
#include "tests/unit/techniques/plane_hit.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>

namespace texel {
namespace {

ViewCamera camera(glm::vec3 eye, glm::vec3 target, float fovDegrees, float aspect) {
    glm::mat4 projection = glm::perspective(glm::radians(fovDegrees), aspect, 0.05f, 100.0f);
    projection[1][1] *= -1.0f; // Vulkan's y down
    const glm::vec3 up = std::abs(glm::normalize(target - eye).y) > 0.99f ? glm::vec3(0, 0, -1)
                                                                          : glm::vec3(0, 1, 0);
    return {glm::lookAt(eye, target, up), projection, eye, 100.0f};
}

double ratioOf(const glm::dmat2& j) {
    const double f = glm::dot(j[0], j[0]) + glm::dot(j[1], j[1]);
    const double d = std::abs(glm::determinant(j));
    if (!(d > 0)) return 1e300;
    const double k = f / d;
    return 0.5 * (k + std::sqrt(std::max(k * k - 4.0, 0.0)));
}

// The plane shape (y = 0, x, z in [-1, 1], uv = ((x + 1) / 2, (z + 1) / 2)) under `model`.
struct Plane {
    glm::dmat4 inverseViewProjModel;
    VkExtent2D extent;
    glm::dmat2 texelsPerUv;

    // The texel coordinates where pixel position (px, py) sees the plane y = 0 (its infinite
    // extension), and the object point, if in front.
    std::optional<glm::dvec2> texelAt(double px, double py, glm::dvec3* object = nullptr) const {
        const std::optional<glm::dvec3> p = test::planeHit(inverseViewProjModel, extent, px, py);
        if (!p) return std::nullopt;
        if (object) *object = *p;
        return texelsPerUv * glm::dvec2((p->x + 1) / 2, (p->z + 1) / 2);
    }
};

struct BruteForce {
    double jacobian = 0; // the largest ratio of the Jacobian at a covered pixel's centre
    double quad = 0;     // the largest of the 2x2 quads' differences (coarse: the quad's first)
    int pixels = 0;
};

BruteForce bruteForce(const ViewCamera& view, VkExtent2D e, const glm::mat4& model,
                      const glm::dmat2& texelsPerUv) {
    const Plane plane{glm::inverse(glm::dmat4(view.viewProj()) * glm::dmat4(model)), e,
                      texelsPerUv};
    BruteForce out;
    constexpr double h = 1e-3;
    for (uint32_t py = 0; py < e.height; ++py)
        for (uint32_t px = 0; px < e.width; ++px) {
            glm::dvec3 p;
            const auto c = plane.texelAt(px + 0.5, py + 0.5, &p);
            if (!c || std::abs(p.x) > 1 || std::abs(p.z) > 1) continue;
            ++out.pixels;
            const auto xp = plane.texelAt(px + 0.5 + h, py + 0.5),
                       xm = plane.texelAt(px + 0.5 - h, py + 0.5),
                       yp = plane.texelAt(px + 0.5, py + 0.5 + h),
                       ym = plane.texelAt(px + 0.5, py + 0.5 - h);
            if (xp && xm && yp && ym)
                out.jacobian = std::max(
                    out.jacobian, ratioOf(glm::dmat2((*xp - *xm) / (2 * h), (*yp - *ym) / (2 * h))));
            const double x0 = (px & ~1u) + 0.5, y0 = (py & ~1u) + 0.5;
            const auto q0 = plane.texelAt(x0, y0), q1 = plane.texelAt(x0 + 1, y0),
                       q2 = plane.texelAt(x0, y0 + 1);
            if (q0 && q1 && q2)
                out.quad = std::max(out.quad, ratioOf(glm::dmat2(*q1 - *q0, *q2 - *q0)));
        }
    return out;
}

glm::dmat2 texelsPerUvOf(double width, double height, double rotateDegrees, glm::dvec2 scale) {
    const double a = glm::radians(rotateDegrees), c = std::cos(a), s = std::sin(a);
    return glm::dmat2(width, 0, 0, height) *
           glm::dmat2(glm::dvec2(c, s) * scale.x, glm::dvec2(-s, c) * scale.y);
}

TEST(FootprintAnisotropy, TheBoundIsNeverBelowAPixelsRatio) {
    const std::optional<PlanarUv> plane = planarUvOf(makePlane());
    ASSERT_TRUE(plane.has_value());
    std::mt19937 random(24);
    std::uniform_real_distribution<float> unit(-1, 1), fov(25, 100), scale(0.3f, 3),
        logSize(5, 10), uvScale(0.5f, 4), angle(0, 360);
    const VkExtent2D extent{96, 64};
    int fired = 0, seen = 0;
    const int cases = 300;
    double worstQuadExcess = 0, worstJacobianExcess = 0, tightest = 1e9;
    for (int i = 0; i < cases; ++i) {
        // Half the eyes near the plane's normal (where the bound should fire), half anywhere.
        const bool frontal = i % 2 == 0;
        const glm::vec3 eye = frontal ? glm::vec3(0.5f * unit(random), 2 + unit(random),
                                                  0.5f * unit(random))
                                      : glm::vec3(3 * unit(random), 3 * unit(random),
                                                  3 * unit(random) + 0.2f);
        const ViewCamera view =
            camera(eye, glm::vec3(0.3f * unit(random), 0, 0.3f * unit(random)), fov(random),
                   float(extent.width) / float(extent.height));
        // The plane tilted about a random axis, scaled unevenly, its texture stretched and
        // turned; the frontal ones a little tilted, with square texels on the plane.
        glm::mat4 model = glm::rotate(glm::mat4(1.0f), (frontal ? 0.3f : 3.0f) * unit(random),
                                      glm::normalize(glm::vec3(unit(random), unit(random), 1)));
        const float sx = scale(random), sz = frontal ? sx : scale(random);
        model = glm::scale(model, glm::vec3(sx, 1, sz));
        const double w = std::exp2(std::floor(logSize(random))),
                     h = frontal ? w : std::exp2(std::floor(logSize(random)));
        const double su = uvScale(random), sv = frontal ? su : uvScale(random);
        const glm::dmat2 t = texelsPerUvOf(w, h, angle(random), glm::dvec2(su, sv));
        const BruteForce exact = bruteForce(view, extent, model, t);
        const double bound = footprintAnisotropyBound(view, extent, model, *plane, t);
        if (exact.pixels == 0) continue;
        ++seen;
        if (bound <= kIsotropicRatio) ++fired;
        EXPECT_GE(bound, exact.jacobian * (1 - 1e-6)) << "case " << i;
        worstJacobianExcess = std::max(worstJacobianExcess, exact.jacobian / bound);
        if (std::isfinite(bound)) {
            worstQuadExcess = std::max(worstQuadExcess, exact.quad / bound);
            tightest = std::min(tightest, bound / exact.jacobian);
        }
        // Where it fires, the quads' own differences keep within kIsotropicRatio too (up to
        // their second-order departure from the Jacobian, printed).
        if (bound <= kIsotropicRatio) {
            EXPECT_LE(exact.quad, kIsotropicRatio * 1.002) << "case " << i;
        }
    }
    std::printf("[ measured ] %d of %d views see the plane, the bound <= %.2f in %d; largest "
                "pixel ratio / bound: Jacobian %.6f, 2x2 quad differences %.6f; the bound's "
                "tightest over-estimate %.4f\n",
                seen, cases, kIsotropicRatio, fired, worstJacobianExcess, worstQuadExcess,
                tightest);
    EXPECT_GT(fired, seen / 10) << "the bound never fires";
}

TEST(FootprintAnisotropy, ThePeersQuadIsRoundAndAGrazingPlaneIsNot) {
    const std::optional<PlanarUv> plane = planarUvOf(makePlane());
    ASSERT_TRUE(plane.has_value());
    const VkExtent2D extent{1280, 720};
    const float aspect = 1280.0f / 720.0f;
    const double a = glm::radians(15.0);
    // texel-bench-peer's quad: the plane turned to face +z, rockwall's 512^2, seen from 15 degrees.
    const glm::vec3 eye(float(2.5 * std::sin(a)), 0, float(2.5 * std::cos(a)));
    const ViewCamera view = camera(eye, glm::vec3(0), 60, aspect);
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0));
    const glm::dmat2 t = texelsPerUvOf(512, 512, 0, glm::dvec2(1));
    const double bound = footprintAnisotropyBound(view, extent, model, *plane, t);
    const BruteForce exact = bruteForce(view, {320, 180}, model, t);
    std::printf("[ measured ] the peer's quad: bound %.4f, brute force (320x180) %.4f\n", bound,
                exact.jacobian);
    EXPECT_LE(bound, kIsotropicRatio);
    EXPECT_GE(bound, exact.jacobian * (1 - 1e-6));
    // filter-plane's receding ground (the eye 1 above a 100-long plane, looking 11 degrees
    // down): towards its horizon the footprints are very long.
    const ViewCamera grazing = camera(glm::vec3(0, 1, 0), glm::vec3(0, -1, -10), 45, 2.0f);
    const glm::mat4 ground = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(2, 0, -50)),
                                        glm::vec3(2, 1, 50));
    const double grazingBound = footprintAnisotropyBound(
        grazing, {256, 128}, ground, *plane, texelsPerUvOf(256, 256, 0, glm::dvec2(1, 25)));
    std::printf("[ measured ] filter-plane's ground: bound %.3g\n", grazingBound);
    EXPECT_GT(grazingBound, 2.0);
    // Out of view: nothing drawn, nothing to bound (1).
    const ViewCamera away = camera(glm::vec3(0, 0, 5), glm::vec3(0, 0, 10), 45, aspect);
    EXPECT_EQ(footprintAnisotropyBound(away, extent, model, *plane, t), 1.0);
}

TEST(FootprintAnisotropy, PlanarUvIsFoundOnlyOnAFlatMeshWithOneAffineMap) {
    const std::optional<PlanarUv> plane = planarUvOf(makePlane(2.0f, 4));
    ASSERT_TRUE(plane.has_value());
    // The plane shape: |d uv / d(a, b)| = 1/2 on both axes (size 2, uv 0..1).
    EXPECT_NEAR(std::abs(glm::determinant(plane->uvPerUnit)), 0.25, 1e-9);
    EXPECT_FALSE(planarUvOf(makeSphere()).has_value());
    Mesh folded = makePlane(2.0f, 2);
    for (Vertex& v : folded.vertices)
        if (v.uv.x > 0.75f) v.uv.x = 1.0f - v.uv.x; // mirrored back: not one affine map
    EXPECT_FALSE(planarUvOf(folded).has_value());
    Mesh bent = makePlane(2.0f, 2);
    bent.vertices[4].position.y = 0.1f; // the middle vertex lifted
    EXPECT_FALSE(planarUvOf(bent).has_value());
    Mesh bare = makePlane();
    bare.hasUVs = false;
    EXPECT_FALSE(planarUvOf(bare).has_value());
}

} // namespace
} // namespace texel
