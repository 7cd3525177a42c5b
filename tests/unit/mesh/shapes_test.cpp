#include "engine/core/error.h"
#include "engine/mesh/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace texel;

namespace {

constexpr float kPi = 3.14159265358979323846f;

// The documented parametrizations, written out again independently of shapes.cpp so that the
// tests check the formulas in the header rather than the implementation against itself.
glm::vec3 spherePoint(float u, float v) {
    float phi = 2 * kPi * (u - 0.5f), theta = kPi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}
glm::vec3 torusPoint(float u, float v, float R, float r) {
    float phi = 2 * kPi * (u - 0.5f), theta = 2 * kPi * v;
    return {(R + r * std::cos(theta)) * std::sin(phi), -r * std::sin(theta),
            (R + r * std::cos(theta)) * std::cos(phi)};
}
glm::vec3 cylinderPoint(float u, float v, float r, float h) {
    float phi = 2 * kPi * (u - 0.5f);
    return {r * std::sin(phi), h * (0.5f - v), r * std::cos(phi)};
}

struct Case {
    const char* name;
    Mesh mesh;
    std::function<glm::vec3(float, float)> P; // parametrization of the curved part (null: planar)
    bool onSurface(const Vertex& v) const { return v.normal.y > -0.999f && v.normal.y < 0.999f; }
};

std::vector<Case> curvedCases() {
    return {
        {"sphere", makeSphere(1.5f, 24, 12),
         [](float u, float v) { return 1.5f * spherePoint(u, v); }},
        {"torus", makeTorus(0.7f, 0.3f, 24, 16),
         [](float u, float v) { return torusPoint(u, v, 0.7f, 0.3f); }},
        {"cylinder", makeCylinder(0.5f, 2.0f, 24, false),
         [](float u, float v) { return cylinderPoint(u, v, 0.5f, 2.0f); }},
    };
}

std::vector<Mesh> allShapes() {
    return {makePlane(2.0f, 4), makeCube(2.0f), makeSphere(1.0f, 16, 8),
            makeCylinder(1.0f, 2.0f, 16, true), makeTorus(0.7f, 0.3f, 16, 8)};
}

} // namespace

TEST(MeshTestShapes, PositionsFollowTheDocumentedParametrization) {
    for (const Case& c : curvedCases())
        for (const Vertex& v : c.mesh.vertices)
            ASSERT_LT(glm::length(v.position - c.P(v.uv.x, v.uv.y)), 1e-5f) << c.name;
}

TEST(MeshTestShapes, NormalsAreUnitAndMatchTheAnalyticNormal) {
    for (const Case& c : curvedCases()) {
        for (const Vertex& v : c.mesh.vertices) {
            ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << c.name;
            // Analytic normal by finite differences: outward = dP/dv x dP/du (the shared
            // orientation).
            float h = 1e-3f;
            float u = std::clamp(v.uv.x, h, 1 - h), w = std::clamp(v.uv.y, h, 1 - h);
            glm::vec3 du = c.P(u + h, w) - c.P(u - h, w), dv = c.P(u, w + h) - c.P(u, w - h);
            glm::vec3 n = glm::normalize(glm::cross(dv, du));
            if (v.uv.y > 0.01f &&
                v.uv.y < 0.99f) { // sphere poles: the difference quotient collapses
                ASSERT_GT(glm::dot(n, v.normal), 0.999f)
                    << c.name << " at uv " << v.uv.x << "," << v.uv.y;
            }
        }
    }
}

TEST(MeshTestShapes, TangentIsDPduAndBitangentSignMatchesDPdv) {
    for (const Case& c : curvedCases()) {
        for (const Vertex& v : c.mesh.vertices) {
            float h = 1e-3f;
            float u = std::clamp(v.uv.x, h, 1 - h), w = std::clamp(v.uv.y, 0.02f, 0.98f);
            glm::vec3 du = glm::normalize(c.P(u + h, w) - c.P(u - h, w));
            glm::vec3 dv = glm::normalize(c.P(u, w + h) - c.P(u, w - h));
            glm::vec3 t(v.tangent);
            ASSERT_NEAR(glm::length(t), 1.0f, 1e-5f) << c.name;
            ASSERT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-5f) << c.name;
            ASSERT_GT(glm::dot(t, du), 0.999f) << c.name << " at uv " << v.uv.x << "," << v.uv.y;
            ASSERT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
            glm::vec3 b = v.tangent.w * glm::cross(v.normal, t);
            ASSERT_GT(glm::dot(b, dv), 0.99f) << c.name << " at uv " << v.uv.x << "," << v.uv.y;
        }
    }
}

TEST(MeshTestShapes, PlaneAndCubeFacesHaveDocumentedFrames) {
    Mesh p = makePlane(2.0f, 3);
    EXPECT_EQ(p.vertices.size(), 16u);
    EXPECT_EQ(p.triangleCount(), 18u);
    for (const Vertex& v : p.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        EXPECT_EQ(v.tangent, glm::vec4(1, 0, 0, -1));
        EXPECT_NEAR(v.position.x, 2.0f * (v.uv.x - 0.5f), 1e-6f);
        EXPECT_NEAR(v.position.z, 2.0f * (v.uv.y - 0.5f), 1e-6f);
    }
    Mesh c = makeCube(2.0f);
    EXPECT_EQ(c.vertices.size(), 24u);
    EXPECT_EQ(c.triangleCount(), 12u);
    for (const Vertex& v : c.vertices) {
        // Every face frame: P moves along T as u grows and along w*cross(N,T) as v grows.
        glm::vec3 t(v.tangent), b = v.tangent.w * glm::cross(v.normal, t);
        glm::vec3 centre = v.normal; // face centre of a size-2 cube
        glm::vec3 expected = centre + 2.0f * (v.uv.x - 0.5f) * t + 2.0f * (v.uv.y - 0.5f) * b;
        EXPECT_LT(glm::length(v.position - expected), 1e-6f);
        if (std::abs(v.normal.y) < 0.5f) {
            EXPECT_LT(b.y, -0.99f); // side faces: v runs down, so images appear upright
        }
    }
}

TEST(MeshTestShapes, TrianglesAreCounterClockwiseFromOutside) {
    for (const Mesh& m : allShapes()) {
        ASSERT_EQ(m.indices.size() % 3, 0u);
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            const Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]],
                         &c = m.vertices[m.indices[t + 2]];
            glm::vec3 fn = glm::cross(b.position - a.position, c.position - a.position);
            ASSERT_GT(glm::length(fn), 0.0f) << m.name << " degenerate triangle " << t / 3;
            for (const Vertex* v : {&a, &b, &c})
                ASSERT_GT(glm::dot(fn, v->normal), 0.0f) << m.name << " triangle " << t / 3;
        }
    }
}

TEST(MeshTestShapes, ClosedShapesEncloseTheirVolume) {
    // Signed volume of a closed, outward-wound mesh is positive and equals the solid's volume.
    auto volume = [](const Mesh& m) {
        double v = 0;
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            glm::dvec3 a = m.vertices[m.indices[t]].position,
                       b = m.vertices[m.indices[t + 1]].position,
                       c = m.vertices[m.indices[t + 2]].position;
            v += glm::dot(a, glm::cross(b, c)) / 6.0;
        }
        return v;
    };
    EXPECT_NEAR(volume(makeCube(2.0f)), 8.0, 1e-5);
    EXPECT_NEAR(volume(makeSphere(1.0f, 128, 64)), 4.0 / 3.0 * kPi, 0.01);
    EXPECT_NEAR(volume(makeCylinder(1.0f, 2.0f, 128, true)), 2.0 * kPi, 0.01);
    EXPECT_NEAR(volume(makeTorus(0.7f, 0.3f, 128, 64)), 2.0 * kPi * kPi * 0.7 * 0.09, 0.01);
}

TEST(MeshTestShapes, UVsCoverTheUnitSquareAndSeamIsDuplicated) {
    for (const Mesh& m : allShapes()) {
        EXPECT_TRUE(m.hasUVs);
        EXPECT_TRUE(m.hasTangents);
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (const Vertex& v : m.vertices) {
            lo = glm::min(lo, v.uv);
            hi = glm::max(hi, v.uv);
        }
        EXPECT_EQ(lo, glm::vec2(0.0f)) << m.name;
        EXPECT_EQ(hi, glm::vec2(1.0f)) << m.name;
        if (m.name == "plane" || m.name == "cube") continue;
        // No triangle spans more than half the texture: nothing interpolates across a seam.
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            if (std::abs(m.vertices[m.indices[t]].normal.y) == 1.0f && m.name == "cylinder")
                continue; // planar-mapped caps
            for (int k = 0; k < 3; ++k) {
                glm::vec2 d =
                    m.vertices[m.indices[t + k]].uv - m.vertices[m.indices[t + (k + 1) % 3]].uv;
                ASSERT_LT(std::abs(d.x), 0.5f) << m.name;
            }
        }
    }
}

TEST(MeshTestShapes, SphereRadiusAndBounds) {
    Mesh s = makeSphere(2.5f, 32, 16);
    for (const Vertex& v : s.vertices)
        ASSERT_NEAR(glm::length(v.position), 2.5f, 1e-5f);
    Bounds b = computeBounds(s);
    EXPECT_NEAR(b.max.y, 2.5f, 1e-6f);
    EXPECT_NEAR(b.min.y, -2.5f, 1e-6f);
    EXPECT_LT(glm::length(b.center()), 1e-5f);
    EXPECT_EQ(s.vertices.size(), 33u * 17u);
}

TEST(MeshTestShapes, MakeShapeByNameFitsTheUnitBox) {
    for (const char* name : {"plane", "cube", "sphere", "cylinder", "torus"}) {
        Mesh m = makeShape(name);
        EXPECT_EQ(m.name, name);
        Bounds b = computeBounds(m);
        EXPECT_LE(b.max.x, 1.0f + 1e-6f) << name;
        EXPECT_GE(b.min.z, -1.0f - 1e-6f) << name;
        EXPECT_GT(b.max.x, 0.9f) << name;
    }
    try {
        makeShape("cone");
        FAIL() << "no error";
    } catch (const InputError& e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("cone"), std::string::npos);
        EXPECT_NE(msg.find("torus"), std::string::npos);
    }
}
