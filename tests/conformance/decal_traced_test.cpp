// Detail polygons with a traced outline (outline = "traced") of an image pattern, against a CPU
// coverage reference that does not trace: the pattern is binary texels (rectangles making an O
// with a hole, an L, a C and a block on the border) written by the test as a gray PNG, so the
// region alpha > 1/2 of its bilinear, edge-clamped interpolant is within half a texel of the
// union of its 1-texels, and the simplified outline within outline_tolerance more. A point of
// the surface (camera rays through the pixel, as in decal_test.cpp) is surely inside when every
// texel within 1/2 + tolerance + 0.1 texels of its (s, t) is 1 (and it is in the slab, on the
// facing side), surely outside when every one is 0 or it is off the decal; a pixel is judged
// only when its 5 x 5 rays within a pixel of its centre agree. The polygons write their (biased)
// depth (a test knob), so a pixel shows a polygon where its depth moved towards the camera,
// whatever the pattern's alpha there: holes and stray pixels are the outline's, not the alpha's.
// A built-in pattern traced (the dome at 1/2) is judged the same way against its exact circle.
#include "engine/core/image_data.h"
#include "engine/scene/scene_loader.h"
#include "tests/conformance/decal_reference.h"

#include <cstdio>

namespace texel::test {
namespace {

using namespace decal;

class TracedDecals : public GpuTest {};

constexpr uint32_t kTexels = 32;
constexpr double kTolerance = 0.5; // outline_tolerance, texels

// The pattern's 1-texels: [x0, x1) x [y0, y1) rectangles, row 0 at t = 0.
struct Rect {
    int x0, y0, x1, y1;
};
const Rect kShapes[] = {
    {2, 2, 14, 6},    {2, 10, 14, 14},  {2, 6, 6, 10},   {10, 6, 14, 10}, // O, hole [6, 10)^2
    {18, 2, 22, 16},  {18, 12, 30, 16},                                   // L
    {4, 18, 16, 22},  {4, 22, 8, 26},   {4, 26, 16, 30},                  // C
    {26, 22, 32, 32},                                                     // on the border
};

bool texelSet(int x, int y) {
    for (const Rect& r : kShapes)
        if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) return true;
    return false;
}

std::filesystem::path writePattern() {
    ImageData img = ImageData::make(kTexels, kTexels, 1, PixelType::U8, ColorSpace::Linear);
    for (uint32_t y = 0; y < kTexels; ++y)
        for (uint32_t x = 0; x < kTexels; ++x)
            img.data<uint8_t>()[y * kTexels + x] = texelSet(int(x), int(y)) ? 255 : 0;
    const std::filesystem::path path = testOutputDir() / "decal_traced_pattern.png";
    saveImage(path, img);
    return path;
}

// Where the traced region surely is at decal coordinates (s, t): 1 surely inside, 0 surely
// outside, -1 unsure.
using Region = std::function<int(glm::dvec2)>;

// The binary texels' region: within m texels of (s, t) all set, or none.
int texelRegion(glm::dvec2 st) {
    const glm::dvec2 l = st;
    const double m = 0.5 + kTolerance + 0.1;
    const double x = l.x * kTexels, y = l.y * kTexels;
    // Texels within m (clamped to the image: the sampler clamps to the edge).
    const int x0 = std::max(0, int(std::floor(x - m))),
              x1 = std::min(int(kTexels) - 1, int(std::floor(x + m)));
    const int y0 = std::max(0, int(std::floor(y - m))),
              y1 = std::min(int(kTexels) - 1, int(std::floor(y + m)));
    int set = 0, all = 0;
    for (int j = y0; j <= y1; ++j)
        for (int i = x0; i <= x1; ++i)
            set += texelSet(i, j), ++all;
    return set == all ? 1 : set == 0 ? 0 : -1;
}

// On the decal (the slab, the square, the facing side) and in the region there.
int classify(const Frame& f, const Surface& s, const Region& region, glm::dvec3 p) {
    const glm::dvec3 l = f.local(p);
    const bool facing = !s.sphere || glm::dot(p, f.n) > 0;
    if (!facing || l.x < 0 || l.x > 1 || l.y < 0 || l.y > 1 || std::abs(l.z) > f.depth / 2)
        return 0;
    return region(glm::dvec2(l));
}

std::vector<int> cpuMask(const Camera& cam, const Surface& s, const Frame& f,
                         const Region& region) {
    std::vector<int> mask(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            int in = 0, out = 0;
            for (int j = -2; j <= 2; ++j)
                for (int i = -2; i <= 2; ++i) {
                    const auto p = s.hit(rayAt(cam, x + 0.5 + 0.5 * i, y + 0.5 + 0.5 * j));
                    const int c = p ? classify(f, s, region, *p) : 0;
                    in += c == 1, out += c == 0;
                }
            mask[y * kSize + x] = in == 25 ? 1 : out == 25 ? 0 : -1;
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
           "specular = 0.0\n[[decal]]\nmesh = 0\noutline = \"traced\"\noutline_threshold = 0.5\n"
           "outline_tolerance = " +
           std::to_string(kTolerance) + "\ncolor = [1.0, 0.0, 0.0]\n" + decal +
           "\n[output]\nwidth = 128\nheight = 128\nbackground = [0.0, 0.0, 0.0]\n";
}

struct Stats {
    int inside = 0, outside = 0, holes = 0, stray = 0;
    double meanRedInside = 0;
};

Stats check(Context& ctx, Allocator& allocator, const std::string& name, const Camera& cam,
            const Surface& surface, const Frame& f, const std::string& decal,
            const Region& region = texelRegion, std::string pattern = {}) {
    if (pattern.empty()) pattern = writePattern().string();
    const Scene scene = loadSceneText(
        sceneText(cam, surface.sphere, "pattern = \"" + pattern + "\"\n" + decal), name, ".");
    Scene bare = scene;
    bare.decals.clear();
    DecalOptions probe;
    probe.writeDepth = true;
    const RenderResult with = render(ctx, allocator, scene, probe);
    const RenderResult without = render(ctx, allocator, bare);
    const std::vector<int> cpu = cpuMask(cam, surface, f, region);
    const float* dz1 = with.depth.data<float>();
    const float* dz0 = without.depth.data<float>();
    auto present = [&](size_t p) { return dz1[p] < dz0[p]; };
    Stats s;
    for (size_t p = 0; p < cpu.size(); ++p) {
        if (cpu[p] == 1) {
            ++s.inside;
            s.holes += !present(p);
            s.meanRedInside += hdrPixel(with.hdr, p).r;
        } else if (cpu[p] == 0) {
            ++s.outside;
            s.stray += present(p);
        }
    }
    if (s.inside) s.meanRedInside /= s.inside;
    std::printf("[ measured ] %s: %d pixels surely inside the traced outline, %d holes; %d surely "
                "outside, %d stray; mean red inside %.3f\n",
                name.c_str(), s.inside, s.holes, s.outside, s.stray, s.meanRedInside);
    saveImage(testOutputDir() / (name + ".png"), with.display);
    if (s.holes || s.stray) saveMismatch(name + "_mismatch", with.display, cpu, present);
    return s;
}

TEST_F(TracedDecals, NoHolesNoStrayPixelsOnAPlane) {
    for (double elevation : {75.0, 45.0, 25.0}) {
        const Camera cam = orbit(elevation, 3.2);
        const Frame f = planeFrame({0.5, 0.5}, {2.2, 2.2}, 15, 1.0);
        const std::string name = "decal_traced_plane_" + std::to_string(int(elevation));
        const Stats s = check(ctx(), allocator(), name, cam, Surface{}, f,
                              "uv = [0.5, 0.5]\nsize = [2.2, 2.2]\nrotate = 15\ndepth = 1.0");
        EXPECT_GT(s.inside, 300) << name;
        EXPECT_GT(s.outside, 300) << name;
        EXPECT_EQ(s.holes, 0) << name;
        EXPECT_EQ(s.stray, 0) << name;
    }
}

TEST_F(TracedDecals, NoHolesNoStrayPixelsOnASphere) {
    const Camera cam = orbit(0, 3.0);
    const Frame f = sphereFrame(0.8, {0.5, 0.5}, {1.0, 1.0}, 0.6);
    const Stats s = check(ctx(), allocator(), "decal_traced_sphere", cam, Surface{true, 0.8}, f,
                          "uv = [0.5, 0.5]\nsize = [1.0, 1.0]\ndepth = 0.6");
    EXPECT_GT(s.inside, 200);
    EXPECT_EQ(s.holes, 0);
    EXPECT_EQ(s.stray, 0);
}

// A built-in pattern traced: the dome (1 - r^2)^2, r = 2 |(s, t) - 1/2|, exceeds 1/2 inside
// r^2 = 1 - sqrt(1/2), a circle of radius 0.2706 in (s, t); judged 1.5 texels of the 256-texel
// grid inside and outside it (half a texel of tolerance, the chords, the bilinear sampling).
TEST_F(TracedDecals, TracedDomeIsItsCircle) {
    const double radius = 0.5 * std::sqrt(1 - std::sqrt(0.5)), margin = 1.5 / 256;
    const Region circle = [&](glm::dvec2 st) {
        const double d = glm::length(st - 0.5);
        return d < radius - margin ? 1 : d > radius + margin ? 0 : -1;
    };
    const Camera cam = orbit(50, 3.2);
    const Frame f = planeFrame({0.5, 0.5}, {2.4, 2.4}, 0, 1.0);
    const Stats s = check(ctx(), allocator(), "decal_traced_dome", cam, Surface{}, f,
                          "uv = [0.5, 0.5]\nsize = [2.4, 2.4]\ndepth = 1.0", circle, "dome");
    EXPECT_GT(s.inside, 1000);
    EXPECT_EQ(s.holes, 0);
    EXPECT_EQ(s.stray, 0);
}

} // namespace
} // namespace texel::test
