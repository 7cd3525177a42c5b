// The material module (shaders/common/surface_material.glsl) is the one source of base colour:
// forward, bump, normal, displacement and the parallax family give the same albedo for the same
// texture, mapping and filter on the same mesh. The scene has no lights, ambient 1 and
// specular 0, so lighting.glsl's radiance is exactly albedo * colour * ambient, whatever normal
// a technique computes; the height techniques get height_scale 0 (bump's and parallax's
// normal and ray offset vanish, displacement's plane stays flat) and normal mapping a map
// derived from that flat field. Each technique's HDR image is compared with forward's, pixel
// by pixel; the reference is forward's image (whose own correctness the mapping and filter
// suites check against the CPU).
#include "engine/scene/scene_loader.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class MaterialModule : public GpuTest {};

constexpr uint32_t kWidth = 128, kHeight = 96;

// A plane receding from the camera (minified towards the top, so mip levels and filters
// matter), or the sphere (for the projection mappings), textured by `texture` through
// `mapping` and `filter`, drawn by `technique` with its height flattened.
Scene flatScene(const std::string& shape, const std::string& technique, const std::string& texture,
                const std::string& mapping, const std::string& filter) {
    std::string own;
    if (technique == "bump") own = "height = \"sine\"\nheight_scale = 0.0\n";
    if (technique == "normal")
        own = "height = \"sine\"\nheight_scale = 0.0\nnormal_map = \"derived\"\n";
    if (technique == "displacement")
        own = "height = \"sine\"\nheight_scale = 0.0\ntess_uniform_level = 8.0\n";
    if (technique == "parallax" || technique == "parallax-limited" || technique == "steep" ||
        technique == "pom" || technique == "relief")
        own = "height = \"sine\"\nheight_scale = 0.0\n";
    const bool plane = shape == "plane";
    const std::string text = std::string(R"(
[camera]
position = )") + (plane ? "[0.0, 0.9, 2.2]" : "[0.0, 0.6, 2.6]") +
                             R"(
target = [0.0, 0.0, -0.3]
fov = 45
[[mesh]]
shape = ")" + shape + R"("
scale = )" + (plane ? "[2.0, 1.0, 2.0]" : "[0.9, 0.9, 0.9]") +
                             R"(
[mesh.material]
technique = ")" + technique + R"("
texture = ")" + texture + R"("
mapping = ")" + mapping + R"("
filter = ")" + filter + R"("
uv_scale = [3.0, 3.0]
ambient = 1.0
specular = 0.0
)" + own + R"(
[output]
width = )" + std::to_string(kWidth) +
                             R"(
height = )" + std::to_string(kHeight) +
                             R"(
background = [0.0, 0.0, 0.0]
)";
    return loadSceneText(text, "material-module", ".");
}

struct Difference {
    double max = 0.0;
    size_t differing = 0, covered = 0;
};

// Over the pixels both images cover (alpha and a non-black forward pixel).
Difference compare(const ImageData& reference, const ImageData& other) {
    Difference d;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec4 a = hdrTexel(reference, x, y), b = hdrTexel(other, x, y);
            if (a.r + a.g + a.b == 0.0) continue; // background
            ++d.covered;
            const double m =
                std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            d.max = std::max(d.max, m);
            d.differing += m > 0.0;
        }
    return d;
}

void expectSameAlbedo(Context& ctx, Allocator& allocator, const std::string& shape,
                      const std::vector<std::string>& others, const std::string& texture,
                      const std::string& mapping, const std::string& filter, double tolerance) {
    const ImageData forward =
        renderHdr(ctx, allocator, flatScene(shape, "forward", texture, mapping, filter));
    for (const std::string& technique : others) {
        const ImageData image =
            renderHdr(ctx, allocator, flatScene(shape, technique, texture, mapping, filter));
        const Difference d = compare(forward, image);
        std::printf("[ measured ] %s, %s, %s mapping, %s filter: %s vs forward: max |diff| %.3g, "
                    "%zu of %zu pixels differ\n",
                    shape.c_str(), texture.c_str(), mapping.c_str(), filter.c_str(),
                    technique.c_str(), d.max, d.differing, d.covered);
        EXPECT_GT(d.covered, size_t(kWidth) * kHeight / 4) << technique;
        EXPECT_LE(d.max, tolerance) << technique << " " << texture;
    }
}

const std::vector<std::string> kParallax = {"parallax", "parallax-limited", "steep", "pom",
                                            "relief"};

// Bump and normal mapping draw the mesh's own triangles and call the module exactly as forward
// does (materialAlbedo at the fragment): the same albedo, bit for bit.
TEST_F(MaterialModule, ImageTextureIsTheSameInEveryTechnique) {
    expectSameAlbedo(ctx(), allocator(), "plane", {"bump", "normal"}, "baked:uv-grid", "uv",
                     "trilinear", 0.0);
}

TEST_F(MaterialModule, FunctionTextureIsTheSameInEveryTechnique) {
    expectSameAlbedo(ctx(), allocator(), "plane", {"bump", "normal"}, "checker", "uv", "trilinear",
                     0.0);
}

// The parallax family reads the module's texture at its hit s (= s0 here) with explicit
// derivatives, materialTextureAt(s, dFdx(s0), dFdy(s0)) with s0 = T uv, where forward
// samples texture(T uv) with implicit ones and hands function textures T dFdx(uv): the same
// footprint up to the rounding of T's product and of the sampler's lod from explicit rather
// than implicit gradients. Measured: a few half-float steps (image ~0.002, function ~0.0002);
// allowed: under one 8-bit display step.
TEST_F(MaterialModule, ParallaxFamilyAgreesToGradientRounding) {
    expectSameAlbedo(ctx(), allocator(), "plane", kParallax, "baked:uv-grid", "uv", "trilinear",
                     1.0 / 255.0);
    expectSameAlbedo(ctx(), allocator(), "plane", kParallax, "checker", "uv", "trilinear",
                     1.0 / 255.0);
}

// The parallax family takes any filter for the base colour now (its ray stays in uv): the
// module's filters with s0's explicit derivatives.
TEST_F(MaterialModule, ParallaxFamilyTakesAnyFilter) {
    expectSameAlbedo(ctx(), allocator(), "plane", {"pom", "relief"}, "baked:uv-grid", "uv",
                     "anisotropic", 1.0 / 255.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"pom", "relief"}, "baked:uv-grid", "uv", "sat",
                     1.0 / 255.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"parallax"}, "checker", "uv", "nearest",
                     1.0 / 255.0);
}

// Displacement makes its own grid of the plane (tess_uniform_level), not the mesh's two
// triangles: the same surface, but uv and its derivatives are interpolated over other
// triangles, so they round differently; the albedo agrees to that rounding (measured ~0.0005,
// allowed one 8-bit display step).
TEST_F(MaterialModule, DisplacedPlaneAgreesToInterpolationRounding) {
    expectSameAlbedo(ctx(), allocator(), "plane", {"displacement"}, "baked:uv-grid", "uv",
                     "trilinear", 1.0 / 255.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"displacement"}, "checker", "uv", "trilinear",
                     1.0 / 255.0);
}

// Displacement takes any mapping and filter now: its vertices carry the displaced point P~ and
// the fragment shader the displaced normal, which the module's projections read.
TEST_F(MaterialModule, DisplacementTakesAnyMappingAndFilter) {
    expectSameAlbedo(ctx(), allocator(), "plane", {"displacement"}, "baked:uv-grid", "planar",
                     "sat", 1.0 / 255.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"displacement"}, "uv-grid", "triplanar",
                     "anisotropic", 1.0 / 255.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"displacement"}, "baked:uv-grid", "cube",
                     "bilinear", 1.0 / 255.0);
}

// Bump and normal mapping take any mapping and filter for the base colour now (their tangent
// frame still needs the mesh's uv): the same albedo as forward's.
TEST_F(MaterialModule, BumpAndNormalTakeAnyMappingAndFilter) {
    const std::vector<std::string> lifted = {"bump", "normal"};
    expectSameAlbedo(ctx(), allocator(), "sphere", lifted, "baked:uv-grid", "spherical",
                     "trilinear", 0.0);
    expectSameAlbedo(ctx(), allocator(), "sphere", lifted, "uv-grid", "triplanar", "anisotropic",
                     0.0);
    expectSameAlbedo(ctx(), allocator(), "plane", lifted, "baked:uv-grid", "planar", "sat", 0.0);
    expectSameAlbedo(ctx(), allocator(), "plane", lifted, "checker", "uv", "reference", 0.0);
}

// A solid texture (engine/scene/solid_texture.h) is a source of the module too: every technique
// that calls materialAlbedo colours the same object point alike. Bump and normal draw the
// mesh's own triangles (bit for bit); displacement its own grid, so its interpolated object
// point rounds differently (one 8-bit step allowed, as for its image textures).
TEST_F(MaterialModule, SolidTextureIsTheSameInEveryTechnique) {
    expectSameAlbedo(ctx(), allocator(), "sphere", {"bump", "normal"}, "wood", "uv", "trilinear",
                     0.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"bump", "normal"}, "marble", "uv", "trilinear",
                     0.0);
    expectSameAlbedo(ctx(), allocator(), "plane", {"displacement"}, "wood", "uv", "trilinear",
                     1.0 / 255.0);
}

// A baked solid texture (solid_eval = "baked") is the module's sampler3D in every technique:
// marble's RGBA volume and fbm's one grey channel (TEXEL_SOLID_GREY).
TEST_F(MaterialModule, BakedSolidTextureIsTheSameInEveryTechnique) {
    for (const char* texture : {"marble", "fbm"}) {
        Scene forward = flatScene("sphere", "forward", texture, "uv", "trilinear");
        Scene bump = flatScene("sphere", "bump", texture, "uv", "trilinear");
        for (Scene* s : {&forward, &bump}) {
            s->meshes[0].material.params.setRaw("solid_eval", std::string("baked"), "test");
            s->meshes[0].material.params.setRaw("solid_resolution", 32.0, "test");
        }
        const Difference d =
            compare(renderHdr(ctx(), allocator(), forward), renderHdr(ctx(), allocator(), bump));
        std::printf("[ measured ] sphere, baked %s 32^3: bump vs forward: max |diff| %.3g, %zu "
                    "of %zu pixels differ\n",
                    texture, d.max, d.differing, d.covered);
        EXPECT_GT(d.covered, size_t(kWidth) * kHeight / 4) << texture;
        EXPECT_EQ(d.max, 0.0) << texture;
    }
}

} // namespace
} // namespace texel::test
