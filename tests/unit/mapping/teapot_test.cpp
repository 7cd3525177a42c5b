// Newell's teapot patches: analytic Pu, Pv against central differences, outward normals
// (the divergence theorem gives a positive volume), the [-1,1]^3 fit, and the mesh built
// without UVs for the projection mappings.
#include "engine/mesh/teapot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace texel {
namespace {

TEST(Teapot, AnalyticDerivativesMatchDifferences) {
    constexpr float h = 1e-3f;
    double worst = 0;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch)
        for (float u = 0.1f; u < 0.95f; u += 0.2f)
            for (float v = 0.1f; v < 0.95f; v += 0.2f) {
                const PatchSample s = evalTeapotPatch(patch, u, v);
                const glm::vec3 du = (evalTeapotPatch(patch, u + h, v).position -
                                      evalTeapotPatch(patch, u - h, v).position) /
                                     (2 * h);
                const glm::vec3 dv = (evalTeapotPatch(patch, u, v + h).position -
                                      evalTeapotPatch(patch, u, v - h).position) /
                                     (2 * h);
                worst = std::max(
                    {worst, double(glm::length(du - s.du)), double(glm::length(dv - s.dv))});
            }
    // Central differences of a cubic have error h^2/6 |P'''| ~ 1e-6 here, plus float rounding
    // of the difference ~ 1e-7 / h = 1e-4.
    std::printf("[ measured ] teapot |Pu, Pv - central differences| <= %.3g\n", worst);
    EXPECT_LT(worst, 5e-3);
}

TEST(Teapot, ClosedOrientedAndFitsTheUnitBox) {
    const Mesh m = makeTeapot(8, false);
    EXPECT_FALSE(m.hasUVs);
    EXPECT_GT(m.triangleCount(), 3500u);
    double volume = 0;
    glm::vec3 lo(1e9f), hi(-1e9f);
    int inward = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const Vertex& b = m.vertices[m.indices[t + 1]];
        const Vertex& c = m.vertices[m.indices[t + 2]];
        volume += glm::dot(a.position, glm::cross(b.position, c.position)) / 6.0;
        // The winding agrees with the analytic normals.
        inward += glm::dot(glm::cross(b.position - a.position, c.position - a.position),
                           a.normal + b.normal + c.normal) < 0;
    }
    for (const Vertex& v : m.vertices) {
        lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
        EXPECT_EQ(v.uv, glm::vec2(0));
    }
    std::printf("[ measured ] teapot: %zu triangles, signed volume %.4f, bounds (%.3f %.3f "
                "%.3f)..(%.3f %.3f %.3f)\n",
                m.triangleCount(), volume, lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
    EXPECT_EQ(inward, 0);
    EXPECT_GT(volume, 0.1); // outward normals (and the spout on +X, the lid on +Y)
    EXPECT_LE(hi.x, 1.0f + 1e-5f);
    EXPECT_GE(lo.x, -1.0f - 1e-5f);
    EXPECT_GT(hi.x, 0.95f); // the spout tip reaches close to the box
    EXPECT_GT(hi.y, 0.4f);
    EXPECT_LT(std::abs(hi.z + lo.z), 1e-4f); // symmetric in z (the data's y)
}

} // namespace
} // namespace texel
