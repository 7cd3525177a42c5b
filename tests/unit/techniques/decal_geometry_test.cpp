// passes/decal's CPU half: the detail polygons are the target's triangles cut to the outline,
// so on a plane they lie in it and cover exactly size.x * size.y; the hull outline of a pattern
// holds its alpha > 0 region and little more; a decal centre off the mesh is an input error
// naming the key.
#include "engine/core/error.h"
#include "engine/mesh/shapes.h"
#include "passes/decal/decal_geometry.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace texel {
namespace {

double area(const std::vector<Vertex>& tris, const glm::mat4& model) {
    double sum = 0;
    for (size_t i = 0; i + 2 < tris.size(); i += 3) {
        const glm::vec3 a = glm::vec3(model * glm::vec4(tris[i].position, 1));
        const glm::vec3 b = glm::vec3(model * glm::vec4(tris[i + 1].position, 1));
        const glm::vec3 c = glm::vec3(model * glm::vec4(tris[i + 2].position, 1));
        sum += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return sum;
}

TEST(DecalGeometry, QuadOnAPlaneCoversItsSizeInThePlane) {
    const Mesh plane = makePlane(2.0f, 4);
    const glm::mat4 model = glm::scale(glm::mat4(1.0f), glm::vec3(1.5f, 1.0f, 1.5f));
    Decal d;
    d.pattern = "solid";
    d.outline = Decal::Outline::Quad;
    d.uv = {0.4f, 0.55f};
    d.size = {1.2f, 0.7f};
    d.rotate = 30;
    d.depth = 0.5f;
    const DecalFrame f = placeDecal(d, plane, model, "decal.0");
    EXPECT_NEAR(f.center.x, 3 * (0.4 - 0.5), 1e-5);
    EXPECT_NEAR(f.center.z, 3 * (0.55 - 0.5), 1e-5);
    EXPECT_NEAR(f.n.y, 1.0, 1e-6);
    const std::vector<Vertex> tris =
        detailPolygons(f, decalOutline(d, patternAlpha(d, nullptr)), plane, model);
    ASSERT_FALSE(tris.empty());
    EXPECT_NEAR(area(tris, model), 1.2 * 0.7, 1e-4);
    for (const Vertex& v : tris) {
        EXPECT_EQ(v.position.y, 0.0f); // in the plane, not above it
        EXPECT_GE(v.uv.x, -1e-5f);
        EXPECT_LE(v.uv.x, 1 + 1e-5f);
        EXPECT_GE(v.uv.y, -1e-5f);
        EXPECT_LE(v.uv.y, 1 + 1e-5f);
    }
}

TEST(DecalGeometry, HullHoldsTheDomeAndLittleMore) {
    Decal d;
    d.pattern = "dome";
    const std::vector<ConvexPiece> pieces = decalOutline(d, patternAlpha(d, nullptr));
    ASSERT_EQ(pieces.size(), 1u);
    const std::vector<glm::vec2>& hull = pieces[0];
    ASSERT_GE(hull.size(), 8u);
    double a = 0;
    for (size_t i = 0; i < hull.size(); ++i) {
        const glm::vec2 p = hull[i], q = hull[(i + 1) % hull.size()];
        a += 0.5 * (p.x * q.y - p.y * q.x); // counter-clockwise: positive
        EXPECT_LE(glm::length(p - glm::vec2(0.5f)), 0.5f + 1.5f / 64.0f);
    }
    const double circle = 3.14159265358979 * 0.25;
    std::printf("[ measured ] dome hull: %zu vertices, area %.4f (circle %.4f)\n", hull.size(), a,
                circle);
    EXPECT_GT(a, circle);
    EXPECT_LT(a, circle * 1.1);
    d.outline = Decal::Outline::Quad;
    d.pattern = "box"; // alpha > 0 on (0.2, 0.8)^2
    const std::vector<ConvexPiece> quads = decalOutline(d, patternAlpha(d, nullptr));
    ASSERT_EQ(quads.size(), 1u);
    const std::vector<glm::vec2>& quad = quads[0];
    ASSERT_EQ(quad.size(), 4u);
    EXPECT_NEAR(quad[0].x, 0.1875, 1e-6); // the 64-grid cell holding 0.2
    EXPECT_NEAR(quad[2].x, 0.8125, 1e-6);
}

TEST(DecalGeometry, CentreOffTheMeshNamesTheKey) {
    const Mesh plane = makePlane();
    Decal d;
    d.uv = {1.5f, 0.5f};
    try {
        placeDecal(d, plane, glm::mat4(1.0f), "decal.3");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'decal.3.uv'"), std::string::npos) << e.what();
    }
}

TEST(DecalGeometry, PositionFindsTheClosestPointAndNormal) {
    const Mesh sphere = makeSphere(1.0f, 64, 32);
    Decal d;
    d.hasPosition = true;
    d.position = {0.0f, 0.0f, 3.0f}; // in front: the closest point is (0, 0, 1)
    const DecalFrame f = placeDecal(d, sphere, glm::mat4(1.0f), "decal.0");
    EXPECT_NEAR(f.center.z, 1.0, 1e-3);
    EXPECT_NEAR(f.n.z, 1.0, 1e-3);
    EXPECT_NEAR(glm::dot(f.t, f.n), 0.0, 1e-5);
    EXPECT_NEAR(glm::dot(f.b, f.n), 0.0, 1e-5);
}

// Vertex normals that cancel (a zero interpolated normal) fall back to the triangle's own normal
// by its winding, so the decal is drawn (docs/scene.md "[[decal]]"); a triangle without area
// there as well is an input error naming the decal.
TEST(DecalGeometry, CancellingVertexNormalsUseTheTriangleNormal) {
    Mesh plane = makePlane(2.0f, 1);
    // Normals that sum to zero wherever they are interpolated: the extreme case of cancelling.
    for (Vertex& v : plane.vertices)
        v.normal = glm::vec3(0.0f);
    Decal d;
    d.outline = Decal::Outline::Quad;
    d.uv = {0.5f, 0.5f};
    bool cancelled = false;
    const DecalFrame f = placeDecal(d, plane, glm::mat4(1.0f), "decal.0");
    EXPECT_TRUE(std::isfinite(f.n.x) && std::isfinite(f.n.y) && std::isfinite(f.n.z));
    EXPECT_NEAR(std::abs(f.n.y), 1.0, 1e-5);
    const std::vector<Vertex> tris =
        detailPolygons(f, decalOutline(d, patternAlpha(d, nullptr)), plane, glm::mat4(1.0f));
    for (const Vertex& v : tris) {
        cancelled = cancelled || glm::length(v.normal) < 0.99f;
        EXPECT_NEAR(glm::length(v.normal), 1.0, 1e-4);
    }
    EXPECT_FALSE(cancelled);
    EXPECT_NEAR(area(tris, glm::mat4(1.0f)), 0.25, 1e-3) << "the whole 0.5 x 0.5 decal";

    Mesh flat = plane; // every triangle collapsed to a line: no normal anywhere
    for (Vertex& v : flat.vertices)
        v.position.z = v.position.x;
    try {
        placeDecal(d, flat, glm::mat4(1.0f), "decal.4");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'decal.4'"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// Random 0/1 texels (a hash of the texel): the worst case for tracing, a loop around nearly
// every cluster.
AlphaGrid noiseGrid(uint32_t size) {
    AlphaGrid g;
    g.width = g.height = size;
    g.values.resize(size_t(size) * size);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            uint32_t h = x * 73856093u ^ y * 19349663u;
            h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
            g.values[size_t(y) * size + x] = (h & 1) ? 1.0f : 0.0f;
        }
    return g;
}

// Issue 25: a traced outline of random noise at outline_tolerance 0 took 61 s at 512^2 and did
// not finish at 4096^2 (simplifying and triangulating grow with vertices x loops). The budget is
// checked on the traced loops, before either runs: exit 2 naming the counts and the budget.
TEST(DecalGeometry, TracedOutlineOverItsBudgetIsRefusedBeforeSimplifying) {
    Decal d;
    d.outline = Decal::Outline::Traced;
    d.outlineTolerance = 0;
    auto messageOf = [&](uint32_t size) -> std::string {
        try {
            decalOutline(d, noiseGrid(size));
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    };
    // 512^2: more vertices than the budget allows.
    std::string msg = messageOf(512);
    std::printf("[ 512^2    ] %s\n", msg.c_str());
    EXPECT_NE(msg.find("over texel's budget of 131072 vertices for a traced outline"),
              std::string::npos)
        << msg;
    // 256^2: fewer vertices, but vertices x loops over 2^25.
    msg = messageOf(256);
    std::printf("[ 256^2    ] %s\n", msg.c_str());
    EXPECT_NE(msg.find("over texel's budget of 33554432 for a traced outline"), std::string::npos)
        << msg;
    // 32^2 noise is within both and is triangulated.
    EXPECT_EQ(messageOf(32), "");
}

} // namespace
} // namespace texel
