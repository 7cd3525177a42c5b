// The directional shadow map's projection holds the whole scene: every corner of the bounds
// lands inside the map and its depth range, and depth grows along the light's travel.
#include "engine/render/shadow_fit.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

glm::vec3 clipOf(const glm::mat4& m, glm::vec3 p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
}

TEST(ShadowFit, BoundsFitInsideTheMapAndDepthRange) {
    const Bounds bounds{{-4.0f, -0.5f, -3.0f}, {4.0f, 2.0f, 3.0f}};
    for (glm::vec3 dir : {glm::vec3(-0.5f, -1.0f, -0.35f), glm::vec3(0.0f, -1.0f, 0.0f),
                          glm::vec3(1.0f, -0.1f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)}) {
        const glm::mat4 m = fitDirectionalShadow(dir, bounds);
        float lo = 1e9f, hi = -1e9f;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x,
                              (corner & 2) ? bounds.max.y : bounds.min.y,
                              (corner & 4) ? bounds.max.z : bounds.min.z);
            const glm::vec3 c = clipOf(m, p);
            EXPECT_LE(std::abs(c.x), 1.0f);
            EXPECT_LE(std::abs(c.y), 1.0f);
            EXPECT_GE(c.z, 0.0f);
            EXPECT_LE(c.z, 1.0f);
            lo = std::min(lo, c.x);
            hi = std::max(hi, c.x);
        }
        // Tight: the corners span most of the map (only the 1 % margin is left).
        EXPECT_GT(hi - lo, 1.9f);
        // Moving along the light's travel direction goes deeper into the map.
        const glm::vec3 c = bounds.center();
        EXPECT_LT(clipOf(m, c).z, clipOf(m, c + 0.1f * glm::normalize(dir)).z);
    }
}

// Each point of the bounds is inside the cube face of its major axis (seen from the light),
// within that face's depth range.
TEST(ShadowFit, PointLightFacesCoverTheirOctants) {
    const Bounds bounds{{-3.0f, 0.0f, -3.0f}, {3.0f, 2.0f, 3.0f}};
    const glm::vec3 light(0.8f, 3.0f, 0.6f);
    const auto faces = fitPointShadow(light, bounds);
    for (float x = -3.0f; x <= 3.0f; x += 0.5f)
        for (float y = 0.0f; y <= 2.0f; y += 0.5f)
            for (float z = -3.0f; z <= 3.0f; z += 0.5f) {
                const glm::vec3 p(x, y, z), d = p - light, a = glm::abs(d);
                const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
                const glm::vec3 c = clipOf(faces[2 * axis + (d[axis] < 0 ? 1 : 0)], p);
                EXPECT_LE(std::abs(c.x), 1.0001f) << x << " " << y << " " << z;
                EXPECT_LE(std::abs(c.y), 1.0001f);
                EXPECT_GE(c.z, 0.0f);
                EXPECT_LE(c.z, 1.0f);
            }
}

} // namespace
} // namespace texel
