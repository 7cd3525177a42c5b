// fitPlane / transformPlane (engine/mesh/mesh_plane.h): the plane a mesh lies in, checked
// against distances computed vertex by vertex here.
#include "engine/mesh/mesh_plane.h"
#include "engine/mesh/shapes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace texel;

namespace {

// The largest distance of `mesh`'s vertices (after `model`) from the world plane `plane`.
float largestDistance(const Mesh& mesh, const glm::mat4& model, const MeshPlane& plane) {
    float most = 0;
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 w(model * glm::vec4(v.position, 1.0f));
        most = std::max(most, std::abs(glm::dot(w - plane.point, plane.normal)));
    }
    return most;
}

// A tilted, non-uniformly scaled quad drawn from both sides (the back's triangles wound the
// other way), so its area vectors cancel if they were summed as they are.
Mesh doubleSidedQuad() {
    Mesh m;
    for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(2, -1), glm::vec2(2, 1), glm::vec2(-1, 1)})
        m.vertices.push_back({glm::vec3(p.x, 0.5f * p.x + 0.25f * p.y + 1.0f, p.y)});
    m.indices = {0, 1, 2, 0, 2, 3, 2, 1, 0, 3, 2, 0};
    return m;
}

TEST(MeshPlane, TheBuiltInPlaneIsItsOwnPlane) {
    const MeshPlane p = fitPlane(makeShape("plane"));
    ASSERT_TRUE(p.valid());
    EXPECT_NEAR(std::abs(p.normal.y), 1.0f, 1e-6f);
    EXPECT_NEAR(p.point.y, 0.0f, 1e-6f);
    EXPECT_LT(p.deviation, 1e-6f);
}

TEST(MeshPlane, ADoubleSidedTiltedQuadKeepsItsNormal) {
    const Mesh quad = doubleSidedQuad();
    const MeshPlane p = fitPlane(quad);
    ASSERT_TRUE(p.valid());
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.5f, 1.0f, -0.25f));
    EXPECT_NEAR(std::abs(glm::dot(p.normal, expected)), 1.0f, 1e-6f);
    EXPECT_LT(p.deviation, 1e-6f);
    EXPECT_LT(largestDistance(quad, glm::mat4(1.0f), p), 1e-6f);
}

TEST(MeshPlane, ABentMeshMeasuresItsDeviation) {
    for (const char* shape : {"cube", "sphere", "torus"}) {
        const Mesh mesh = makeShape(shape);
        const MeshPlane p = fitPlane(mesh);
        ASSERT_TRUE(p.valid()) << shape;
        // The plane through the middle of the spread: its deviation is the largest distance.
        EXPECT_NEAR(p.deviation, largestDistance(mesh, glm::mat4(1.0f), p), 1e-5f) << shape;
        EXPECT_GT(p.deviation, 0.1f) << shape;
    }
}

TEST(MeshPlane, TransformedDeviationIsTheWorldDistance) {
    // A bent quad (one corner lifted) under rotation, non-uniform scale and translation: the
    // world deviation transformPlane derives equals the vertices' distances computed in the
    // world, and the plane stays through the spread's middle.
    Mesh quad = doubleSidedQuad();
    quad.vertices[2].position.y += 0.2f;
    const MeshPlane object = fitPlane(quad);
    glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(3, -1, 2));
    model = glm::rotate(model, 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
    model = glm::scale(model, glm::vec3(2.0f, 0.5f, 3.0f));
    const MeshPlane world = transformPlane(object, model);
    ASSERT_TRUE(world.valid());
    EXPECT_NEAR(glm::length(world.normal), 1.0f, 1e-6f);
    EXPECT_GT(world.deviation, 0.01f);
    EXPECT_NEAR(world.deviation, largestDistance(quad, model, world), 1e-5f);
}

TEST(MeshPlane, NoAreaNoPlane) {
    Mesh line;
    line.vertices = {{glm::vec3(0)}, {glm::vec3(1, 0, 0)}, {glm::vec3(2, 0, 0)}};
    line.indices = {0, 1, 2};
    EXPECT_FALSE(fitPlane(line).valid());
    EXPECT_FALSE(fitPlane(Mesh{}).valid());
    // A transform that flattens the plane's normal away.
    const MeshPlane p = fitPlane(makeShape("plane"));
    EXPECT_FALSE(transformPlane(p, glm::scale(glm::mat4(1.0f), glm::vec3(1, 0, 1))).valid());
}

} // namespace
