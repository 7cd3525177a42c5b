// MikkTSpace tangent generation (engine/mesh/tangents.h) on meshes written here, and the
// KHR_texture_transform matrix against the markers of the TextureTransformTest sample.
#include "engine/mesh/gltf_primitive.h"
#include "engine/mesh/tangents.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

namespace texel {
namespace {

Vertex vertex(glm::vec3 p, glm::vec2 uv) {
    Vertex v;
    v.position = p;
    v.normal = glm::vec3(0, 0, 1);
    v.uv = uv;
    return v;
}

// Two unit quads side by side in z = 0; the right one's u runs backwards (a mirrored uv seam
// at x = 1, as a symmetric model's). v runs down the image along -y.
Mesh mirroredQuads() {
    Mesh m;
    m.vertices = {vertex({0, 0, 0}, {0, 1}), vertex({1, 0, 0}, {1, 1}), vertex({1, 1, 0}, {1, 0}),
                  vertex({0, 1, 0}, {0, 0}), vertex({2, 0, 0}, {0, 1}), vertex({2, 1, 0}, {0, 0})};
    m.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    m.hasUVs = true;
    return m;
}

TEST(MikkTSpace, PlanarQuadHasTheUvFrame) {
    Mesh m = mirroredQuads();
    m.indices.resize(6); // the left quad only
    computeMikkTSpaceTangents(m);
    ASSERT_TRUE(m.hasTangents);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        // texel's convention: w * cross(N, T) = -y = dP/dv (v down the image along -y).
        EXPECT_EQ(v.tangent.w, -1.0f);
    }
}

TEST(MikkTSpace, MirroredSeamSplitsTheSharedVertices) {
    Mesh m = mirroredQuads();
    computeMikkTSpaceTangents(m);
    // The seam's two vertices (1, 0, 0) and (1, 1, 0) serve both orientations: one copy each.
    EXPECT_EQ(m.vertices.size(), 8u);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const bool right = m.vertices[m.indices[t]].position.x +
                               m.vertices[m.indices[t + 1]].position.x +
                               m.vertices[m.indices[t + 2]].position.x >
                           3.0f;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 tan = m.vertices[m.indices[t + k]].tangent;
            // Left: u along +x; right: u along -x, the other orientation.
            EXPECT_NEAR(tan.x, right ? -1.0f : 1.0f, 1e-6f) << "triangle " << t / 3;
            EXPECT_EQ(tan.w, right ? 1.0f : -1.0f) << "triangle " << t / 3;
        }
    }
}

TEST(MikkTSpace, IdenticalVerticesAreWeldedAndAngleWeighted) {
    // Two triangles around the origin given with unshared (duplicated) centre corners, a 90 and
    // a 45 degree corner there, each with its own uv map: welded, the centre gets one tangent,
    // the angle-weighted mean of the faces' unit dP/du.
    Mesh m;
    const glm::vec3 c(0, 0, 0), a(1, 0, 0), b(0, 1, 0), d(-1, 1, 0);
    m.vertices = {vertex(c, {0, 0}), vertex(a, {1, 0}),  vertex(b, {0, -1}),
                  vertex(c, {0, 0}), vertex(b, {0, -1}), vertex(d, {-1, -1.5f})};
    m.indices = {0, 1, 2, 3, 4, 5};
    m.hasUVs = true;
    computeMikkTSpaceTangents(m);
    EXPECT_EQ(m.vertices.size(), 6u); // vertices are kept (only split, never merged)
    // The second face's dP/du from its edges and uv differences (the first's is +x).
    const glm::dvec3 e1(b - c), e2(d - c);
    const glm::dvec2 s1(0, -1), s2(-1, -1.5);
    const double det = s1.x * s2.y - s1.y * s2.x;
    const glm::dvec3 t2 = glm::normalize((e1 * s2.y - e2 * s1.y) / det);
    const glm::dvec3 want = glm::normalize(glm::half_pi<double>() * glm::dvec3(1, 0, 0) +
                                           glm::quarter_pi<double>() * t2);
    const glm::vec4 got = m.vertices[m.indices[0]].tangent;
    // Welded: the centre's two copies have one tangent, the groups' sum over both faces.
    EXPECT_EQ(m.vertices[m.indices[3]].tangent, got);
    EXPECT_NEAR(glm::length(glm::dvec3(glm::vec3(got)) - want), 0.0, 1e-6);
}

// TextureTransformTest (Khronos sample, in Debian's assimp-testmodels): the arrow image's tip
// is at uv (0.778, 0.778); the "Correct" markers sit where the transformed uv reaches it, on
// quads whose uv (0, 0) is the top-left corner and (1, 1) the bottom-right, 1 unit a side.
TEST(TextureTransform, MatchesTheSampleModelsCorrectMarkers) {
    const glm::vec2 tip(0.7778f, 0.7778f);
    // Rotation 22.5 deg: marker at (-0.079, -0.516) from the quad's centre, so
    // uv (0.5 - 0.079, 0.5 + 0.516); the "Error" marker (the opposite sense) at (0.516, 0.079).
    const glm::mat3 r = gltf::textureTransformMatrix({0, 0}, 0.39269908f, {1, 1});
    const glm::vec2 correct(glm::vec2(r * glm::vec3(0.5f - 0.0790f, 0.5f + 0.5163f, 1)));
    const glm::vec2 error(glm::vec2(r * glm::vec3(0.5f + 0.5163f, 0.5f - 0.0790f, 1)));
    EXPECT_LT(glm::length(correct - tip), 2e-3f);
    EXPECT_GT(glm::length(error - tip), 0.3f);
    // Scale 1.5: marker at (0.0185, -0.0185).
    const glm::mat3 s = gltf::textureTransformMatrix({0, 0}, 0, {1.5f, 1.5f});
    EXPECT_LT(glm::length(glm::vec2(s * glm::vec3(0.5185f, 0.5185f, 1)) - tip), 2e-3f);
    // All: offset (-0.2, -0.1), rotation 0.3, scale 1.5; marker (0.1 a side) at (-0.07, -0.25):
    // the tip lands within its half-width.
    const glm::mat3 all = gltf::textureTransformMatrix({-0.2f, -0.1f}, 0.3f, {1.5f, 1.5f});
    EXPECT_LT(glm::length(glm::vec2(all * glm::vec3(0.43f, 0.75f, 1)) - tip), 0.05f);
}

} // namespace
} // namespace texel
