// Decals (passes/decal) against CPU references written from docs/scene.md "[[decal]]", not
// from the shaders or decal_geometry.cpp: each pixel's camera ray (through any point of the
// pixel, no projection matrix) hits the analytic plane or sphere, and the hit's decal
// coordinates (s, t, d) come from the decal frame written out here by hand for the centre
// chosen (the surface's own tangents there).
//  - Detail polygons neither z-fight nor float: every pixel the CPU says is inside the decal
//    (with a one-pixel margin) shows it, none outside does, from steep to grazing views; and with
//    the polygons writing their depth (a test knob), their depth is the surface's within the
//    depth bias (|dz| <= 1.25 (|constant| r + |slope| m) + 2 r, r the D32 step, m the depth
//    slope). (A fragment behind the surface fails the depth test and shows as a hole.)
//    Without the bias the same polygons do fight (a check that the test can see it).
//  - Projected decals: the pixels that change are the CPU's projection of the box onto the
//    plane or the sphere, within a pixel; every other pixel is byte-identical (display and
//    HDR) to the render without the decal; the graph reads the frame's depth as a sampled image
//    after the opaque pass wrote it.
#include "engine/scene/scene_loader.h"
#include "tests/conformance/decal_reference.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <string>

namespace texel::test {
namespace {

using namespace decal;

class Decals : public GpuTest {};

// Inside the polygon decal's outline (solid pattern: the whole square) and slab, on the side
// the decal faces; or inside the projected decal's box.
bool inDecal(const Frame& f, const Surface& s, glm::dvec3 p) {
    const glm::dvec3 l = f.local(p);
    const bool facing = !s.sphere || glm::dot(p, f.n) > 0;
    return facing && l.x >= 0 && l.x <= 1 && l.y >= 0 && l.y <= 1 && std::abs(l.z) <= f.depth / 2;
}

// Per pixel: 1 when the decal covers the pixel for sure (every point within one pixel of its
// centre is inside), 0 when it surely does not, -1 on the edge.
std::vector<int> cpuMask(const Camera& cam, const Surface& s, const Frame& f) {
    std::vector<int> mask(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            int in = 0, out = 0;
            for (int j = -2; j <= 2; ++j)
                for (int i = -2; i <= 2; ++i) {
                    const auto p = s.hit(rayAt(cam, x + 0.5 + 0.5 * i, y + 0.5 + 0.5 * j));
                    (p && inDecal(f, s, *p) ? in : out)++;
                }
            mask[y * kSize + x] = out == 0 ? 1 : in == 0 ? 0 : -1;
        }
    return mask;
}

std::string sceneText(const Camera& cam, bool sphere, const std::string& decal) {
    auto v3 = [](glm::vec3 v) {
        return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) +
               "]";
    };
    return "[camera]\nposition = " + v3(cam.position) + "\ntarget = " + v3(cam.target) +
           "\nfov = " + std::to_string(cam.fov) + "\n[[mesh]]\n" +
           (sphere ? "shape = \"sphere\"\nscale = [0.8, 0.8, 0.8]\n"
                   : "shape = \"plane\"\nscale = [1.5, 1.0, 1.5]\n") +
           "[mesh.material]\ntexture = \"white\"\ncolor = [0.2, 0.5, 0.2]\nambient = 1.0\n"
           "specular = 0.0\n[[decal]]\nmesh = 0\npattern = \"solid\"\n" +
           decal + "\n[output]\nwidth = 128\nheight = 128\nbackground = [0.0, 0.0, 0.0]\n";
}

struct PolygonStats {
    int inside = 0, holes = 0, stray = 0, beyondBias = 0;
    double maxDz = 0, maxDzOverAllowed = 0, maxViewDistance = 0;
};

// Detail polygons over the surface: coverage against the CPU mask, and (writing depth) their
// depth against the surface's.
PolygonStats checkPolygons(Context& ctx, Allocator& allocator, const std::string& name,
                           const Camera& cam, const Surface& surface, const Frame& f,
                           const std::string& decal, const DepthBias& bias = kDetailPolygonBias) {
    const Scene scene = loadSceneText(sceneText(cam, surface.sphere, decal), name, ".");
    Scene bare = scene;
    bare.decals.clear();
    DecalOptions probe;
    probe.writeDepth = true;
    probe.polygonBias = bias;
    const RenderResult with = render(ctx, allocator, scene, probe);
    const RenderResult without = render(ctx, allocator, bare);
    const std::vector<int> cpu = cpuMask(cam, surface, f);
    const float* dz1 = with.depth.data<float>();
    const float* dz0 = without.depth.data<float>();
    // The decal is red (1, 0, 0) over a (0.2, 0.5, 0.2) surface, unlit (ambient 1).
    auto shows = [&](size_t p) {
        const glm::vec3 c = hdrPixel(with.hdr, p);
        return c.r > 0.6f && c.g < 0.3f;
    };
    const double n = cam.near, fa = cam.far;
    auto viewZ = [&](double d) { return n * fa / (fa - d * (fa - n)); }; // Vulkan [0, 1] depth
    PolygonStats s;
    for (uint32_t y = 1; y + 1 < kSize; ++y)
        for (uint32_t x = 1; x + 1 < kSize; ++x) {
            const size_t p = y * kSize + x;
            if (cpu[p] == 0) s.stray += shows(p);
            if (cpu[p] != 1) continue;
            ++s.inside;
            s.holes += !shows(p);
            // Depth: in front of the surface by at most the bias the rasterizer adds,
            // |constant| r + |slope| m, m the polygon's max(|dz/dx|, |dz/dy|). m is bounded by
            // the steepest one-pixel depth step of the surface within 3 pixels (a triangle's
            // slope is its chord's, steeper than the smooth surface's at a sphere's apex).
            const double dz = double(dz1[p]) - double(dz0[p]);
            double slope = 0;
            for (int j = -3; j <= 3; ++j)
                for (int i = -3; i <= 3; ++i) {
                    const int qx = int(x) + i, qy = int(y) + j;
                    if (qx < 1 || qy < 1 || qx >= int(kSize) || qy >= int(kSize)) continue;
                    const size_t q = size_t(qy) * kSize + size_t(qx);
                    for (size_t o : {q - 1, q - kSize})
                        if (dz0[q] < 1 && dz0[o] < 1)
                            slope = std::max(slope, std::abs(double(dz0[q]) - double(dz0[o])));
                }
            int e;
            std::frexp(double(dz0[p]), &e);
            const double r = std::ldexp(1.0, e - 24); // D32's step at this depth (2^(e-n))
            const double allowed =
                1.25 * (std::abs(bias.constant) * r + std::abs(bias.slope) * slope) + 2 * r;
            s.beyondBias += std::abs(dz) > allowed;
            s.maxDz = std::max(s.maxDz, std::abs(dz));
            s.maxDzOverAllowed = std::max(s.maxDzOverAllowed, std::abs(dz) / allowed);
            s.maxViewDistance =
                std::max(s.maxViewDistance, std::abs(viewZ(dz1[p]) - viewZ(dz0[p])));
        }
    std::printf("[ measured ] %s: %d pixels inside, %d holes, %d stray; depth in front by <= "
                "%.3g (%.2f x the bias bound, %.3g view units), %d beyond the bias\n",
                name.c_str(), s.inside, s.holes, s.stray, s.maxDz, s.maxDzOverAllowed,
                s.maxViewDistance, s.beyondBias);
    if (s.holes || s.stray) saveMismatch(name, with.display, cpu, shows);
    return s;
}

TEST_F(Decals, DetailPolygonsNeitherFightNorFloatOnAPlane) {
    // From 60 degrees above the plane down to 6 (84 degrees from its normal).
    for (double elevation : {60.0, 30.0, 15.0, 6.0}) {
        const Camera cam = orbit(elevation, 3.2);
        const Frame f = planeFrame({0.45, 0.55}, {1.4, 0.9}, 25, 0.7);
        const std::string name = "decal_plane_" + std::to_string(int(elevation));
        const PolygonStats s = checkPolygons(ctx(), allocator(), name, cam, Surface{}, f,
                                             "uv = [0.45, 0.55]\nsize = [1.4, 0.9]\nrotate = 25");
        EXPECT_GT(s.inside, 100) << name;
        EXPECT_EQ(s.holes, 0) << name;
        EXPECT_EQ(s.stray, 0) << name;
        EXPECT_EQ(s.beyondBias, 0) << name;
    }
}

TEST_F(Decals, DetailPolygonsNeitherFightNorFloatOnASphere) {
    // Facing the camera, and turned 67.5 degrees away from it (a vertex column of the 64 x 32
    // sphere, so the mesh's frame there is the analytic one).
    const Camera cam = orbit(0, 3.0);
    const Surface sphere{true, 0.8};
    for (double u : {0.5, 0.6875}) {
        const Frame f = sphereFrame(0.8, {u, 0.5}, {0.6, 0.5}, 0.3);
        const std::string name = "decal_sphere_u" + std::to_string(int(u * 1e4));
        const PolygonStats s =
            checkPolygons(ctx(), allocator(), name, cam, sphere, f,
                          "uv = [" + std::to_string(u) + ", 0.5]\nsize = [0.6, 0.5]\ndepth = 0.3");
        EXPECT_GT(s.inside, 100) << name;
        EXPECT_EQ(s.holes, 0) << name;
        EXPECT_EQ(s.stray, 0) << name;
        EXPECT_EQ(s.beyondBias, 0) << name;
    }
}

// The same polygons without depth bias: rounding puts some of them behind the surface they were
// cut from, and LESS_OR_EQUAL then drops those pixels -- the z-fight the bias is for.
TEST_F(Decals, WithoutBiasDetailPolygonsFight) {
    int holes = 0;
    for (double elevation : {30.0, 6.0}) {
        const Camera cam = orbit(elevation, 3.2);
        const Frame f = planeFrame({0.45, 0.55}, {1.4, 0.9}, 25, 0.7);
        const PolygonStats s = checkPolygons(
            ctx(), allocator(), "decal_nobias_" + std::to_string(int(elevation)), cam, Surface{}, f,
            "uv = [0.45, 0.55]\nsize = [1.4, 0.9]\nrotate = 25", DepthBias{});
        holes += s.holes;
    }
    EXPECT_GT(holes, 0) << "unbiased coplanar polygons should fight somewhere";
}

struct ProjectedStats {
    int inside = 0, missing = 0, touchedOutside = 0, edge = 0;
};

ProjectedStats checkProjected(Context& ctx, Allocator& allocator, const std::string& name,
                              const Camera& cam, const Surface& surface, const Frame& f,
                              const std::string& decal, std::string* dump = nullptr) {
    const Scene scene = loadSceneText(
        sceneText(cam, surface.sphere, "kind = \"projected\"\ncolor = [0.2, 0.4, 1.0]\n" + decal),
        name, ".");
    Scene bare = scene;
    bare.decals.clear();
    const RenderResult with = render(ctx, allocator, scene);
    const RenderResult without = render(ctx, allocator, bare);
    if (dump) *dump = with.graphDump;
    const std::vector<int> cpu = cpuMask(cam, surface, f);
    auto touched = [&](size_t p) {
        return std::memcmp(with.display.data<uint8_t>() + 4 * p,
                           without.display.data<uint8_t>() + 4 * p, 4) != 0 ||
               std::memcmp(with.hdr.data<uint16_t>() + 4 * p, without.hdr.data<uint16_t>() + 4 * p,
                           8) != 0;
    };
    ProjectedStats s;
    for (size_t p = 0; p < cpu.size(); ++p) {
        if (cpu[p] == -1) {
            ++s.edge;
            continue;
        }
        if (cpu[p] == 1) {
            ++s.inside;
            s.missing += !touched(p);
        } else {
            s.touchedOutside += touched(p);
        }
    }
    std::printf("[ measured ] %s: %d pixels inside the box's projection, %d of them untouched; "
                "%d edge pixels (within a pixel of the CPU's outline) not judged; %d pixels "
                "outside changed\n",
                name.c_str(), s.inside, s.missing, s.edge, s.touchedOutside);
    if (s.missing || s.touchedOutside) saveMismatch(name, with.display, cpu, touched);
    return s;
}

TEST_F(Decals, ProjectedBoxMatchesTheCpuProjectionOnAPlane) {
    struct Case {
        double elevation;
        glm::dvec2 uv, size;
        double rotate, depth;
    };
    // The last one holds the camera (a box's far faces are what it draws).
    for (const Case& c :
         {Case{50, {0.55, 0.4}, {1.2, 0.8}, -30, 0.6}, Case{12, {0.55, 0.4}, {1.2, 0.8}, -30, 0.6},
          Case{50, {0.55, 0.4}, {1.0, 5.0}, 0, 8.0}}) {
        const Camera cam = orbit(c.elevation, 3.2);
        const Frame f = planeFrame(c.uv, c.size, c.rotate, c.depth);
        const std::string name = "decal_projected_plane_" + std::to_string(int(c.elevation)) +
                                 "_depth" + std::to_string(int(c.depth * 10));
        auto num = [](double v) { return std::to_string(v); };
        const ProjectedStats s = checkProjected(
            ctx(), allocator(), name, cam, Surface{}, f,
            "uv = [" + num(c.uv.x) + ", " + num(c.uv.y) + "]\nsize = [" + num(c.size.x) + ", " +
                num(c.size.y) + "]\nrotate = " + num(c.rotate) + "\ndepth = " + num(c.depth));
        EXPECT_GT(s.inside, 100) << name;
        EXPECT_EQ(s.missing, 0) << name;
        EXPECT_EQ(s.touchedOutside, 0) << name;
    }
}

TEST_F(Decals, ProjectedBoxMatchesTheCpuProjectionOnASphere) {
    // A box thinner than the cap it covers: its far face (d = -0.1) cuts the corners off, so
    // the mask is the square's projection intersected with a circle on the sphere.
    const Camera cam = orbit(20, 3.0);
    const Frame f = sphereFrame(0.8, {0.5, 0.5}, {0.6, 0.6}, 0.2);
    std::string dump;
    const ProjectedStats s =
        checkProjected(ctx(), allocator(), "decal_projected_sphere", cam, Surface{true, 0.8}, f,
                       "uv = [0.5, 0.5]\nsize = [0.6, 0.6]\ndepth = 0.2", &dump);
    EXPECT_GT(s.inside, 100);
    EXPECT_EQ(s.missing, 0);
    EXPECT_EQ(s.touchedOutside, 0);

    // The decal pass samples the depth the opaque pass wrote: the graph orders them and makes
    // the barrier from the declared accesses (dump: "pass N 'NAME' [KIND]" and its uses).
    const size_t at = dump.find("'projected decals' [");
    ASSERT_NE(at, std::string::npos) << dump;
    const std::string block = dump.substr(at, dump.find("\npass ", at) - at);
    std::printf("%s\n", block.c_str());
    EXPECT_NE(block.find("reads  image 'depth'"), std::string::npos) << block;
    EXPECT_LT(dump.find("'forward' ["), at) << dump;
}

} // namespace
} // namespace texel::test
namespace texel::test {
namespace {
using namespace decal;
// How kDetailPolygonBias was chosen (slow: run with --gtest_also_run_disabled_tests): holes and
// the largest lift over the surface for each bias, over the plane and sphere views above.
TEST_F(Decals, DISABLED_BiasSweep) {
    for (float slope : {0.0f, -1.0f / 256, -1.0f / 64, -1.0f / 16, -0.25f, -1.0f})
        for (float constant : {0.0f, -4.0f}) {
            int holes = 0;
            double maxView = 0;
            for (double elevation : {60.0, 30.0, 15.0, 6.0}) {
                const Camera cam = orbit(elevation, 3.2);
                const Frame f = planeFrame({0.45, 0.55}, {1.4, 0.9}, 25, 0.7);
                const PolygonStats s =
                    checkPolygons(ctx(), allocator(), "sweep", cam, Surface{}, f,
                                  "uv = [0.45, 0.55]\nsize = [1.4, 0.9]\nrotate = 25",
                                  DepthBias{true, constant, slope, 0});
                holes += s.holes;
                maxView = std::max(maxView, s.maxViewDistance);
            }
            for (double u : {0.5, 0.6875}) {
                const Frame f = sphereFrame(0.8, {u, 0.5}, {0.6, 0.5}, 0.3);
                const PolygonStats s = checkPolygons(
                    ctx(), allocator(), "sweep", orbit(0, 3.0), Surface{true, 0.8}, f,
                    "uv = [" + std::to_string(u) + ", 0.5]\nsize = [0.6, 0.5]\ndepth = 0.3",
                    DepthBias{true, constant, slope, 0});
                holes += s.holes;
                maxView = std::max(maxView, s.maxViewDistance);
            }
            std::printf("SWEEP slope %g constant %g: holes %d, max view distance %.3g\n", slope,
                        constant, holes, maxView);
        }
}
} // namespace
} // namespace texel::test
