// passes/decal's traced outlines against references that do not trace: the region where the
// pattern's bilinear, edge-clamped alpha exceeds the threshold, measured by sampling that
// interpolant on a fine grid (8 x 8 points per texel), for shapes whose areas are known --
// a disc, an annulus (a hole), several concave letters of binary texels (pieces, holes) -- and
// the triangulation checked to neither overlap nor miss: its area equals the loops' signed
// area, and at sample points the count of triangles covering each is exactly the region's
// even-odd inside test (0 or 1, never 2).
#include "engine/io/load_pattern.h"
#include "engine/mesh/shapes.h"
#include "passes/decal/decal_geometry.h"
#include "passes/decal/outline_trace.h"
#include "passes/decal/polygon_triangulate.h"
#include "tests/unit/io/assets.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

namespace texel {
namespace {

AlphaGrid grid(uint32_t w, uint32_t h, const std::function<float(glm::vec2)>& f) {
    AlphaGrid g{w, h, std::vector<float>(size_t(w) * h)};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            g.values[size_t(y) * w + x] = f((glm::vec2(x, y) + 0.5f) / glm::vec2(w, h));
    return g;
}

// Binary texels from rows of text, row 0 at t = 0 ('#' = 1).
AlphaGrid letters(const std::vector<std::string>& rows) {
    AlphaGrid g{uint32_t(rows[0].size()), uint32_t(rows.size()), {}};
    for (const std::string& r : rows)
        for (char c : r)
            g.values.push_back(c == '#' ? 1.0f : 0.0f);
    return g;
}

// The bilinear interpolant of the texel centres, clamped to the edge texels (the GPU's
// sampling of the pattern with a linear filter and clamp to edge), written from that definition.
float bilinear(const AlphaGrid& g, glm::vec2 st) {
    const float x = st.x * g.width - 0.5f, y = st.y * g.height - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    auto at = [&](int i, int j) {
        return g.at(uint32_t(std::clamp(i, 0, int(g.width) - 1)),
                    uint32_t(std::clamp(j, 0, int(g.height) - 1)));
    };
    const int i = int(fx), j = int(fy);
    return (1 - ay) * ((1 - ax) * at(i, j) + ax * at(i + 1, j)) +
           ay * ((1 - ax) * at(i, j + 1) + ax * at(i + 1, j + 1));
}

double referenceArea(const AlphaGrid& g, float threshold) {
    constexpr int kPer = 8;
    const uint32_t nx = g.width * kPer, ny = g.height * kPer;
    size_t in = 0;
    for (uint32_t y = 0; y < ny; ++y)
        for (uint32_t x = 0; x < nx; ++x)
            in += bilinear(g, (glm::vec2(x, y) + 0.5f) / glm::vec2(nx, ny)) > threshold;
    return double(in) / (double(nx) * ny);
}

double loopsArea(const std::vector<Loop>& loops) {
    double a = 0;
    for (const Loop& l : loops)
        a += signedArea(l);
    return a;
}

double perimeter(const std::vector<Loop>& loops, glm::vec2 scale) {
    double p = 0;
    for (const Loop& l : loops)
        for (size_t i = 0; i < l.size(); ++i)
            p += glm::length((l[(i + 1) % l.size()] - l[i]) * scale);
    return p;
}

struct TriangulationCheck {
    double area = 0;
    int overlaps = 0, misses = 0, samples = 0;
};

// Triangle areas, and at a grid of sample points (off any grid line) how many triangles
// cover each against the region's inside test.
TriangulationCheck checkTriangles(const std::vector<Loop>& loops,
                                  const std::vector<Triangle2>& tris) {
    TriangulationCheck c;
    for (const Triangle2& t : tris) {
        const double a = 0.5 * ((double(t[1].x) - t[0].x) * (double(t[2].y) - t[0].y) -
                                (double(t[2].x) - t[0].x) * (double(t[1].y) - t[0].y));
        EXPECT_GE(a, 0) << "a clockwise triangle";
        c.area += a;
    }
    constexpr int kN = 397; // prime: samples avoid the texel grid's lines
    for (int y = 0; y < kN; ++y)
        for (int x = 0; x < kN; ++x) {
            const glm::vec2 p((x + 0.37f) / kN, (y + 0.61f) / kN);
            int covering = 0;
            for (const Triangle2& t : tris) {
                auto side = [&](glm::vec2 a, glm::vec2 b) {
                    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
                };
                covering += side(t[0], t[1]) > 0 && side(t[1], t[2]) > 0 && side(t[2], t[0]) > 0;
            }
            const bool in = insideRegion(loops, p);
            ++c.samples;
            c.overlaps += covering > 1;
            c.misses += covering != (in ? 1 : 0) && covering <= 1;
        }
    return c;
}

struct Shape {
    const char* name;
    AlphaGrid alpha;
    float threshold;
    size_t outers, holes;
};

void expectTraced(const Shape& s, float tolerance) {
    const std::vector<Loop> traced = traceOutline(s.alpha, s.threshold);
    const std::vector<Loop> loops =
        simplifyOutline(traced, tolerance, s.alpha.width, s.alpha.height);
    size_t outers = 0, holes = 0, vertices = 0, tracedVertices = 0;
    for (const Loop& l : loops)
        (signedArea(l) > 0 ? outers : holes)++, vertices += l.size();
    for (const Loop& l : traced)
        tracedVertices += l.size();
    EXPECT_EQ(outers, s.outers) << s.name;
    EXPECT_EQ(holes, s.holes) << s.name;
    const double texel = 1.0 / (double(s.alpha.width) * s.alpha.height);
    const double ref = referenceArea(s.alpha, s.threshold);
    const double area = loopsArea(loops), tracedArea = loopsArea(traced);
    // Traced: within 1/8 texel along the boundary (the sampled reference's own error, and the
    // straight segments through each cell); simplified: plus the tolerance along it.
    const double per = perimeter(traced, glm::vec2(s.alpha.width, s.alpha.height));
    const double allowTraced = (0.125 * per + 4) * texel;
    const double allow = allowTraced + tolerance * per * texel;
    const std::vector<Triangle2> tris = triangulateRegion(loops);
    const TriangulationCheck c = checkTriangles(loops, tris);
    std::printf("[ measured ] %s: %zu outer loops, %zu holes, %zu -> %zu vertices (tolerance %.2g "
                "texels); area: reference %.5f, traced %.5f (%+.2f texels, allowed %.1f), "
                "simplified %.5f (%+.2f texels, allowed %.1f); %zu triangles, area %.5f "
                "(%.2g from the loops'), %d of %d samples covered twice, %d missed or extra\n",
                s.name, outers, holes, tracedVertices, vertices, tolerance, ref, tracedArea,
                (tracedArea - ref) / texel, allowTraced / texel, area, (area - ref) / texel,
                allow / texel, tris.size(), c.area, c.area - area, c.overlaps, c.samples, c.misses);
    EXPECT_NEAR(tracedArea, ref, allowTraced) << s.name;
    EXPECT_NEAR(area, ref, allow) << s.name;
    EXPECT_NEAR(c.area, area, 1e-6) << s.name;
    EXPECT_EQ(c.overlaps, 0) << s.name;
    // A sample exactly on an edge may fall between triangles; none here.
    EXPECT_EQ(c.misses, 0) << s.name;
}

std::vector<Shape> shapes() {
    // A smooth disc (alpha 2 - r / 0.15 clamped: 1/2 at r = 0.225) and an annulus (a hole).
    AlphaGrid disc = grid(64, 64, [](glm::vec2 p) {
        return std::clamp(2.0f - glm::length(p - 0.5f) / 0.15f, 0.0f, 1.0f);
    });
    AlphaGrid ring = grid(96, 80, [](glm::vec2 p) {
        const float r = glm::length(p - 0.5f);
        return std::clamp(1.0f - std::abs(r - 0.3f) / 0.1f, 0.0f, 1.0f);
    });
    // Concave letters, one with two holes (B), an island inside a hole (the O's dot), touching
    // the square's border (the bar on the left), and a diagonal saddle (the two corner texels).
    AlphaGrid text = letters({
        "##..................#...",
        "##.#####...######...#...",
        "##.#...#...#....#.......",
        "##.#...#...#.##.#..#....",
        "##.#####...#.##.#...#...",
        "##.#...#...#....#..#.#..",
        "##.#...#...######.#...#.",
        "##.#####................",
        "##......................",
        "##.##.....####...#...#..",
        "##.##.....#..#...#...#..",
        "##.#####..#..#...#####..",
        "##.#####..####.......#..",
        "##...................#..",
        "##....................#.",
        "##.....................#",
    });
    // A sieve: one piece with 64 holes (single 0-texels, each a diamond of alpha < 1/2).
    AlphaGrid sieve = grid(32, 32, [](glm::vec2 p) {
        const int x = int(p.x * 32), y = int(p.y * 32);
        return x % 4 == 2 && y % 4 == 2 ? 0.0f : 1.0f;
    });
    return {{"disc", disc, 0.5f, 1, 0},
            {"sieve", sieve, 0.5f, 1, 64},
            {"disc at alpha > 0.9", disc, 0.9f, 1, 0},
            {"annulus", ring, 0.5f, 1, 1},
            {"letters", text, 0.5f, 16, 4}};
}

Shape shape(const std::string& name) {
    for (const Shape& s : shapes())
        if (s.name == name) return s;
    ADD_FAILURE() << "no shape " << name;
    return shapes()[0];
}

TEST(OutlineTrace, DiscAnnulusAndLettersUnsimplified) {
    for (const Shape& s : shapes())
        expectTraced(s, 0.0f);
}

TEST(OutlineTrace, SimplifiedWithinTolerance) {
    for (float tolerance : {0.25f, 0.5f, 1.0f})
        for (const Shape& s : shapes())
            expectTraced(s, tolerance);
}

TEST(OutlineTrace, DiscAreaMatchesTheCircle) {
    // The exact region of the smooth disc: r < 0.225 where 2 - r / 0.15 > 1/2 (away from the
    // clamp, the interpolant of a cone is within the cone's curvature error of it); traced
    // unsimplified, and simplified within half a texel (chords inside the circle).
    const Shape s = shape("disc");
    const std::vector<Loop> traced = traceOutline(s.alpha, 0.5f);
    const std::vector<Loop> loops = simplifyOutline(traced, 0.5f, 64, 64);
    const double circle = 3.14159265358979 * 0.225 * 0.225;
    const double area = loopsArea(traced), simple = loopsArea(loops);
    std::printf("[ measured ] disc r = 0.225 on 64^2 texels: circle %.6f, traced %.6f (%+.3f%%), "
                "simplified %.6f (%+.3f%%)\n",
                circle, area, 100 * (area - circle) / circle, simple,
                100 * (simple - circle) / circle);
    EXPECT_NEAR(area, circle, 0.002 * circle);
    // Chords within half a texel of the circle of 14.4 texels: at most 2 * 0.5 / 14.4 of it.
    EXPECT_LT(simple, area);
    EXPECT_GT(simple, (1 - 2 * 0.5 / 14.4) * circle);
}

TEST(OutlineTrace, SimplifiedVerticesStayWithinTolerance) {
    const Shape s = shape("annulus");
    const float tolerance = 0.5f;
    const std::vector<Loop> traced = traceOutline(s.alpha, s.threshold);
    const std::vector<Loop> simple =
        simplifyOutline(traced, tolerance, s.alpha.width, s.alpha.height);
    ASSERT_EQ(traced.size(), simple.size());
    const glm::vec2 scale(s.alpha.width, s.alpha.height);
    double worst = 0;
    for (size_t l = 0; l < traced.size(); ++l)
        for (glm::vec2 p : traced[l]) {
            double best = INFINITY;
            const Loop& q = simple[l];
            for (size_t i = 0; i < q.size(); ++i) {
                const glm::dvec2 a = glm::dvec2(q[i] * scale),
                                 b = glm::dvec2(q[(i + 1) % q.size()] * scale);
                const glm::dvec2 x = glm::dvec2(p * scale);
                const double t =
                    std::clamp(glm::dot(x - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
                best = std::min(best, glm::length(x - (a + t * (b - a))));
            }
            worst = std::max(worst, best);
        }
    std::printf("[ measured ] annulus: farthest traced vertex %.3f texels from the simplified "
                "loop (tolerance %.2f)\n",
                worst, tolerance);
    EXPECT_LE(worst, tolerance + 1e-4);
}

TEST(OutlineTrace, NothingAboveTheThresholdTracesNothing) {
    const AlphaGrid empty = grid(8, 8, [](glm::vec2) { return 0.3f; });
    EXPECT_TRUE(traceOutline(empty, 0.5f).empty());
    // Everything above it: the square itself.
    const std::vector<Loop> full = traceOutline(empty, 0.1f);
    ASSERT_EQ(full.size(), 1u);
    EXPECT_NEAR(signedArea(simplifyOutline(full, 0.5f, 8, 8)[0]), 1.0, 1e-6);
}

// The smallest images: one texel above the threshold is the whole square (clamped to the edge),
// below it nothing; and an image's quad and hull hold its alpha > 0 texels grown by half a
// texel (the reach of bilinear filtering), clamped to the square.
TEST(OutlineTrace, OneTexelAndImageQuadHull) {
    Decal d;
    d.patternImage = "one";
    d.outline = Decal::Outline::Traced;
    d.outlineThreshold = 0.5f;
    const AlphaGrid one{1, 1, {1.0f}}, none{1, 1, {0.25f}};
    double area = 0;
    for (const ConvexPiece& p : decalOutline(d, one))
        area += signedArea(p);
    EXPECT_NEAR(area, 1.0, 1e-6);
    EXPECT_TRUE(decalOutline(d, none).empty());
    const AlphaGrid dot = letters({"....", ".#..", "....", "...."});
    d.outline = Decal::Outline::Quad;
    const std::vector<ConvexPiece> quad = decalOutline(d, dot);
    ASSERT_EQ(quad.size(), 1u);
    EXPECT_NEAR(signedArea(quad[0]), 0.5 * 0.5, 1e-6); // texel 1 grown: [0.125, 0.625]^2
    d.outline = Decal::Outline::Hull;
    const std::vector<ConvexPiece> hull = decalOutline(d, dot);
    ASSERT_EQ(hull.size(), 1u);
    EXPECT_NEAR(signedArea(hull[0]), 0.5 * 0.5, 1e-6);
}

TEST(OutlineTrace, DetailPolygonsOfATracedOutlineCoverItsArea) {
    // The decal level: a plane larger than the decal, the letters traced; the polygons' area in
    // world units is the region's times size.x * size.y.
    const Shape s = shape("letters");
    Decal d;
    d.outline = Decal::Outline::Traced;
    d.outlineThreshold = 0.5f;
    d.outlineTolerance = 0.5f;
    d.patternImage = "letters"; // an image pattern: the alpha given
    d.size = {1.2f, 0.8f};
    const std::vector<ConvexPiece> pieces = decalOutline(d, s.alpha);
    const Mesh plane = makePlane(2.0f, 8);
    const DecalFrame f = placeDecal(d, plane, glm::mat4(1.0f), "decal.0");
    const std::vector<Vertex> tris = detailPolygons(f, pieces, plane, glm::mat4(1.0f));
    double area = 0;
    for (size_t i = 0; i + 2 < tris.size(); i += 3)
        area += 0.5 * glm::length(glm::cross(tris[i + 1].position - tris[i].position,
                                             tris[i + 2].position - tris[i].position));
    const double region = loopsArea(
        simplifyOutline(traceOutline(s.alpha, 0.5f), 0.5f, s.alpha.width, s.alpha.height));
    std::printf("[ measured ] letters on a plane: %zu pieces, %zu triangles, area %.6f, region x "
                "size %.6f\n",
                pieces.size(), tris.size() / 3, area, region * 1.2 * 0.8);
    EXPECT_NEAR(area, region * 1.2 * 0.8, 1e-4);
}

TEST(OutlineTrace, NoiseAssetTracesWithHoles) {
    const std::filesystem::path assets = test::assetsDir();
    if (assets.empty()) GTEST_SKIP() << "assets folder not found (set TEXEL_ASSETS)";
    const ImageData noise = loadPatternImage(assets / "noise" / "noise_128.png");
    Decal d;
    d.patternImage = "noise";
    const AlphaGrid alpha = patternAlpha(d, &noise);
    for (float threshold : {0.5f, 0.7f}) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<Loop> loops =
            simplifyOutline(traceOutline(alpha, threshold), 0.5f, alpha.width, alpha.height);
        const std::vector<Triangle2> tris = triangulateRegion(loops);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        size_t holes = 0;
        for (const Loop& l : loops)
            holes += signedArea(l) < 0;
        double triArea = 0;
        for (const Triangle2& t : tris)
            triArea += 0.5 * ((t[1].x - t[0].x) * (t[2].y - t[0].y) -
                              (t[2].x - t[0].x) * (t[1].y - t[0].y));
        const double ref = referenceArea(alpha, threshold), area = loopsArea(loops);
        const double texel = 1.0 / (128.0 * 128.0);
        std::printf("[ measured ] noise_128 at alpha > %.1f: %zu loops (%zu holes), %zu triangles "
                    "in %.1f ms; area %.5f, reference %.5f (%+.1f texels), triangles %.5f\n",
                    threshold, loops.size(), holes, tris.size(), ms, area, ref,
                    (area - ref) / texel, triArea);
        EXPECT_GT(loops.size(), 1u);
        EXPECT_GT(holes, 100u);
        EXPECT_NEAR(triArea, area, 1e-5);
        const TriangulationCheck c = checkTriangles(loops, tris);
        std::printf("[ measured ] noise_128 at alpha > %.1f: %d of %d samples covered twice, %d "
                    "missed or extra\n",
                    threshold, c.overlaps, c.samples, c.misses);
        EXPECT_EQ(c.overlaps, 0);
        EXPECT_EQ(c.misses, 0);
        const double per = perimeter(loops, glm::vec2(128));
        EXPECT_NEAR(area, ref, (0.625 * per + 4) * texel);
    }
}

// A real height map as the pattern (the detail-methods-image scene's): castell_wall's stones
// at gray > 1/2, many concave pieces, traced within a texel; area against the sampled
// reference and the triangulation's, and the time it takes at 1024^2.
TEST(OutlineTrace, CastellWallHeightMapTraces) {
    const std::filesystem::path assets = test::assetsDir();
    if (assets.empty()) GTEST_SKIP() << "assets folder not found (set TEXEL_ASSETS)";
    const ImageData wall = loadPatternImage(assets / "castell_wall" / "castell_wall_gk_v01_hm.jpg");
    Decal d;
    d.patternImage = "wall";
    const AlphaGrid alpha = patternAlpha(d, &wall);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Loop> traced = traceOutline(alpha, 0.5f);
    const auto t1 = std::chrono::steady_clock::now();
    const std::vector<Loop> loops = simplifyOutline(traced, 1.0f, alpha.width, alpha.height);
    const auto t2 = std::chrono::steady_clock::now();
    const std::vector<Triangle2> tris = triangulateRegion(loops);
    const auto t3 = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
    };
    size_t holes = 0, vertices = 0, tracedVertices = 0;
    for (const Loop& l : loops)
        holes += signedArea(l) < 0, vertices += l.size();
    for (const Loop& l : traced)
        tracedVertices += l.size();
    double triArea = 0;
    for (const Triangle2& t : tris)
        triArea += 0.5 * ((double(t[1].x) - t[0].x) * (double(t[2].y) - t[0].y) -
                          (double(t[2].x) - t[0].x) * (double(t[1].y) - t[0].y));
    const double ref = referenceArea(alpha, 0.5f), area = loopsArea(loops);
    const double texel = 1.0 / (double(alpha.width) * alpha.height);
    const double per = perimeter(traced, glm::vec2(alpha.width, alpha.height));
    std::printf("[ measured ] castell_wall_hm at gray > 0.5: %zu loops (%zu holes), %zu -> %zu "
                "vertices, %zu triangles; trace %.0f ms, simplify %.0f ms, triangulate %.0f ms; "
                "area %.5f, reference %.5f (%+.0f texels over %.0f texels of outline), "
                "triangles %.5f\n",
                loops.size(), holes, tracedVertices, vertices, tris.size(), ms(t0, t1), ms(t1, t2),
                ms(t2, t3), area, ref, (area - ref) / texel, per, triArea);
    EXPECT_GT(loops.size() - holes, 20u);
    EXPECT_NEAR(triArea, area, 1e-5);
    EXPECT_NEAR(area, ref, (0.125 + 1.0) * per * texel);
}

} // namespace
} // namespace texel
