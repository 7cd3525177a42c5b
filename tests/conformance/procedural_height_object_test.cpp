// height = "solid" baked at the object point (height_space = "object",
// passes/procedural/procedural_height.h): the mesh drawn over its uv square, the solid texture
// evaluated at each covered texel's object-space point, uncovered texels near a chart dilated.
// Checked on lavapipe against CPU code: the baked texels against the CPU solid texture
// (engine/reference/solid_textures.h, in double) at the points of a mesh with known uv -> point
// (the plane's formula; the sphere's triangles rasterized over uv on the CPU), and the images
// the height techniques derive from a baked height (relief's quadtree, displacement's min-max
// levels) against the same techniques given the same field as an EXR file.
#include "engine/io/save_image.h"
#include "engine/mesh/shapes.h"
#include "engine/reference/solid_textures.h"
#include "engine/scene/solid_texture.h"
#include "passes/procedural/procedural_height.h"
#include "tests/conformance/baked_height_scene.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/solid_reference_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace texel::test {
namespace {

class ProceduralHeightObject : public GpuTest {};

// The solid texture's height at object point p (moved into the material's solid frame).
double cpuSolidHeight(const Material& m, glm::dvec3 p) {
    const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(m)));
    const glm::dvec3 q(toFrame * glm::dvec4(p, 1.0));
    return ref::solidHeight(m.texture, q, solidParams(m)).value;
}

// The CPU's rasterization of `mesh` over its uv square at n^2 texel centres (v = 0 the top row):
// the barycentric blend of the triangle's vertex positions where one covers the centre.
std::vector<std::optional<glm::dvec3>> cpuPointsOverUv(const Mesh& mesh, uint32_t n) {
    std::vector<std::optional<glm::dvec3>> out(size_t(n) * n);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex* v[3] = {&mesh.vertices[mesh.indices[t]], &mesh.vertices[mesh.indices[t + 1]],
                              &mesh.vertices[mesh.indices[t + 2]]};
        const glm::dvec2 a(v[0]->uv), b(v[1]->uv), c(v[2]->uv);
        const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (area == 0.0) continue;
        const glm::dvec2 lo = glm::min(a, glm::min(b, c)) * double(n),
                         hi = glm::max(a, glm::max(b, c)) * double(n);
        for (int j = std::max(0, int(std::floor(lo.y))); j < std::min(int(n), int(hi.y) + 1); ++j)
            for (int i = std::max(0, int(std::floor(lo.x))); i < std::min(int(n), int(hi.x) + 1);
                 ++i) {
                const glm::dvec2 s = (glm::dvec2(i, j) + 0.5) / double(n);
                const double wa = ((b.x - s.x) * (c.y - s.y) - (c.x - s.x) * (b.y - s.y)) / area;
                const double wb = ((c.x - s.x) * (a.y - s.y) - (a.x - s.x) * (c.y - s.y)) / area;
                const double wc = 1.0 - wa - wb;
                if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
                out[size_t(j) * n + i] = wa * glm::dvec3(v[0]->position) +
                                         wb * glm::dvec3(v[1]->position) +
                                         wc * glm::dvec3(v[2]->position);
            }
    }
    return out;
}

struct Errors {
    double worst = 0, sum = 0;
    size_t count = 0;
    void add(double d) { worst = std::max(worst, d), sum += d, ++count; }
    double mean() const { return count ? sum / double(count) : 0.0; }
};

// float32 noise and interpolated points against double: fbm's value moves ~1e-6 per octave,
// and the rasterizer's interpolated point is off by ~1e-7 of the mesh's size, times the noise's
// slope (|grad| < ~10 at solid_frequency 3). Tolerance 1e-4, as the uv bake's.
constexpr double kTolerance = 1e-4;

// The plane, P(u, v) = 2 (u - 1/2, 0, v - 1/2) (engine/mesh/shapes.h), covers its uv square: every
// texel is covered and is the solid texture at that point.
TEST_F(ProceduralHeightObject, PlaneTexelsAreTheSolidAtTheirPoints) {
    const Scene scene = heightScene("normal", "texture = \"fbm\"\nsolid_frequency = 3.0\n"
                                              "solid_seed = 7\nsolid_rotate = [20.0, 0.0, 35.0]\n"
                                              "height = \"solid\"\nheight_space = \"object\"\n"
                                              "height_resolution = 256\n");
    const Material& m = scene.meshes[0].material;
    FrameRenderer renderer(ctx(), allocator(), scene);
    uint32_t n = 0;
    const std::vector<glm::dvec4> got = readBakedHeight(ctx(), allocator(), renderer, n);
    ASSERT_EQ(n, 256u); // height_resolution
    Errors e;
    size_t uncovered = 0;
    double lo = 1e9, hi = -1e9;
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec2 s = (glm::dvec2(i, j) + 0.5) / double(n);
            const double want = cpuSolidHeight(m, {2.0 * (s.x - 0.5), 0.0, 2.0 * (s.y - 0.5)});
            const glm::dvec4 t = got[size_t(j) * n + i];
            uncovered += t.a != 1.0;
            e.add(std::abs(t.r - want));
            lo = std::min(lo, want), hi = std::max(hi, want);
        }
    std::printf("[ measured ] fbm baked at the plane's object points, %u^2: GPU vs CPU max "
                "|error| %.2e, mean %.2e (h spans [%.3f, %.3f]); %zu texels uncovered\n",
                n, e.worst, e.mean(), lo, hi, uncovered);
    EXPECT_EQ(uncovered, 0u);
    EXPECT_LT(e.worst, kTolerance);
    EXPECT_GT(hi - lo, 0.2); // a field, not a constant
}

// The sphere's uv is one-to-one into [0, 1]^2 (its poles' triangles leave gaps in uv): each
// texel a triangle covers (found by the CPU's own rasterization) is the solid texture at the
// triangle's point there; each uncovered texel within kHeightDilation of a covered one is that
// nearest covered texel's height (alpha 0.5); the u = 0 and u = 1 columns, neighbours on the
// surface across the seam, agree as the surface's heights do, unlike the uv slice's.
TEST_F(ProceduralHeightObject, SphereTexelsAreTheSolidAtItsTrianglesPoints) {
    const Scene scene = heightScene("normal",
                                    "texture = \"marble\"\nsolid_frequency = 2.0\n"
                                    "marble_frequency = 1.5\nsolid_seed = 3\n"
                                    "height = \"solid\"\nheight_space = \"object\"\n"
                                    "height_resolution = 128\n",
                                    "sphere");
    const Material& m = scene.meshes[0].material;
    FrameRenderer renderer(ctx(), allocator(), scene);
    uint32_t n = 0;
    const std::vector<glm::dvec4> got = readBakedHeight(ctx(), allocator(), renderer, n);
    ASSERT_EQ(n, 128u);
    const std::vector<std::optional<glm::dvec3>> points = cpuPointsOverUv(makeShape("sphere"), n);
    Errors e, chord;
    size_t covered = 0, missed = 0, dilated = 0, wrongDilation = 0;
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec4 t = got[size_t(j) * n + i];
            if (const auto& p = points[size_t(j) * n + i]) {
                ++covered;
                missed += t.a != 1.0;
                e.add(std::abs(t.r - cpuSolidHeight(m, *p)));
                // How far the triangles' flat points are from the sphere's (informative).
                chord.add(std::abs(t.r - cpuSolidHeight(m, glm::normalize(*p))));
                continue;
            }
            // The dilation's rule: the nearest covered texel in the window, first in row order.
            int best = 2 * kHeightDilation * kHeightDilation + 1;
            std::optional<glm::dvec4> want;
            for (int y = -kHeightDilation; y <= kHeightDilation; ++y)
                for (int x = -kHeightDilation; x <= kHeightDilation; ++x) {
                    const int a = int(i) + x, b = int(j) + y;
                    if (a < 0 || b < 0 || a >= int(n) || b >= int(n)) continue;
                    if (x * x + y * y >= best || !points[size_t(b) * n + a]) continue;
                    best = x * x + y * y, want = got[size_t(b) * n + a];
                }
            if (!want) {
                wrongDilation += t != glm::dvec4(0.0);
                continue;
            }
            ++dilated;
            wrongDilation += t.a != 0.5 || t.r != want->r;
        }
    // Columns 0 and n - 1 are one texel apart on the surface, as columns n/2 - 1 and n/2 are:
    // the baked height steps across the seam as it does inside the chart, while the uv slice
    // (solid_space uv's h(s, 0) at the same texels) jumps there.
    Errors seam, inside, seamUv, insideUv;
    for (uint32_t j = n / 8; j < n - n / 8; ++j) {
        const size_t row = size_t(j) * n;
        seam.add(std::abs(got[row].r - got[row + n - 1].r));
        inside.add(std::abs(got[row + n / 2 - 1].r - got[row + n / 2].r));
        auto slice = [&](uint32_t i) {
            return cpuSolidHeight(m, {(i + 0.5) / double(n), (j + 0.5) / double(n), 0.0});
        };
        seamUv.add(std::abs(slice(0) - slice(n - 1)));
        insideUv.add(std::abs(slice(n / 2 - 1) - slice(n / 2)));
    }
    std::printf("[ measured ] marble baked at the sphere's points, %u^2: %zu texels covered, GPU "
                "vs CPU max |error| %.2e, mean %.2e; vs the true sphere's points mean %.2e; %zu "
                "dilated; mean |step| across the u seam %.4f, inside %.4f (the uv slice: "
                "%.4f, %.4f)\n",
                n, covered, e.worst, e.mean(), chord.mean(), dilated, seam.mean(), inside.mean(),
                seamUv.mean(), insideUv.mean());
    EXPECT_GT(covered, size_t(n) * n * 9 / 10);
    EXPECT_EQ(missed, 0u);
    EXPECT_LT(e.worst, kTolerance);
    EXPECT_GT(dilated, 0u); // the poles' gaps
    EXPECT_EQ(wrongDilation, 0u);
    EXPECT_LT(seam.mean(), 2.0 * inside.mean());
    EXPECT_GT(seamUv.mean(), 4.0 * insideUv.mean()); // the seam a uv bake would have
}

// A render's pixels compared: mean, 99th percentile and max of the largest channel difference.
struct RenderDiff {
    double mean = 0, p99 = 0, max = 0;
    size_t covered = 0;
};
RenderDiff compareRenders(const ImageData& a, const ImageData& b) {
    std::vector<double> diffs;
    RenderDiff r;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x) {
            const glm::dvec4 pa = hdrTexel(a, x, y), pb = hdrTexel(b, x, y);
            double d = 0;
            for (int k = 0; k < 3; ++k)
                d = std::max(d, std::abs(pa[k] - pb[k]));
            diffs.push_back(d);
            r.covered += std::abs(pa.r) + std::abs(pa.g) + std::abs(pa.b) > 0.0;
        }
    std::sort(diffs.begin(), diffs.end());
    for (double d : diffs)
        r.mean += d / double(diffs.size());
    r.p99 = diffs[diffs.size() * 99 / 100];
    r.max = diffs.back();
    return r;
}

// The field of `baked`'s height image (channel R, level 0) written as a float EXR.
std::filesystem::path heightAsFile(Context& ctx, Allocator& allocator, const Scene& baked,
                                   const std::string& name) {
    FrameRenderer renderer(ctx, allocator, baked);
    uint32_t n = 0;
    const std::vector<glm::dvec4> field = readBakedHeight(ctx, allocator, renderer, n);
    ImageData image = ImageData::make(n, n, 1, PixelType::F32, ColorSpace::Linear);
    for (size_t i = 0; i < field.size(); ++i)
        image.data<float>()[i] = float(field[i].r);
    const std::filesystem::path file = testOutputDir() / name;
    saveImage(file, image);
    return file;
}

// The images derived from a baked height are the ones a file of the same field gets: relief's
// quadtree over an object-space bake, and displacement's min-max levels (tess_error_bound
// "range", its default) over texture spectral's field, which before were built from files only.
// Each technique renders the baked height and the same field as an EXR (R32F; the bake's own
// values, so only the mip chains differ: a blit chain for the file, a compute box for the bake);
// the renders agree to well under an 8-bit step (mean < 1e-3, 99 % of pixels < 4e-3).
TEST_F(ProceduralHeightObject, DerivedLevelsOfABakedHeightAreAFilesOf) {
    struct Case {
        const char* technique;
        std::string material; // with height = "solid"
        std::string extra;    // the technique's keys, the same for both
        const char* derived;  // the image both must derive
    };
    const Case cases[] = {
        {"relief",
         "texture = \"fbm\"\nsolid_space = \"uv\"\nsolid_frequency = 3.0\nsolid_seed = 2\n"
         "height = \"solid\"\nheight_space = \"object\"\nheight_resolution = 256\n",
         "parallax_view = \"hit\"\nrelief_accel = \"quadtree\"\n", "height_max"},
        {"displacement",
         "texture = \"spectral\"\nspectral_beta = 3.0\nspectral_size = 256\nsolid_seed = 11\n"
         "height = \"solid\"\n",
         "displacement_path = \"tessellation\"\ntess_error_pixels = 1.0\n", "height_range"},
    };
    for (const Case& c : cases) {
        const Scene baked = heightScene(c.technique, c.material + c.extra);
        const std::filesystem::path file = heightAsFile(
            ctx(), allocator(), baked, std::string("baked_height_") + c.technique + ".exr");
        std::string fromFile = c.material;
        fromFile.replace(fromFile.find("height = \"solid\"\n"), 17,
                         "height = \"" + file.string() + "\"\n");
        // The bake's own keys do nothing with a file; texture spectral's stays the colour.
        for (const char* key : {"height_space = \"object\"\n", "height_resolution = 256\n"})
            if (fromFile.find(key) != std::string::npos)
                fromFile.erase(fromFile.find(key), std::string(key).size());
        const Scene filed = heightScene(c.technique, fromFile + c.extra);
        for (const Scene* s : {&baked, &filed}) {
            FrameRenderer renderer(ctx(), allocator(), *s);
            EXPECT_TRUE(renderer.gpuScene().draws()[0].images.count(c.derived))
                << c.technique << ": no " << c.derived;
        }
        const RenderDiff d = compareRenders(renderHdr(ctx(), allocator(), baked),
                                            renderHdr(ctx(), allocator(), filed));
        std::printf("[ measured ] %s (%s from the bake): baked height vs the same field as a "
                    "file: mean |difference| %.2e, 99th percentile %.2e, max %.2e (%zu pixels)\n",
                    c.technique, c.derived, d.mean, d.p99, d.max, d.covered);
        EXPECT_GT(d.covered, 5000u) << c.technique;
        EXPECT_LT(d.mean, 1e-3) << c.technique;
        EXPECT_LT(d.p99, 4e-3) << c.technique;
    }
}

} // namespace
} // namespace texel::test
