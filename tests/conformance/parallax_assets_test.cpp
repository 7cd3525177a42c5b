// The parallax family on real height maps (../shared/assets, label `assets`; skipped without
// them): rockwall_height.bmp (256^2) and castell_wall's _hm (1024^2) against the exact trace of
// their bilinear surfaces. A 20^2-texel crop from each image's centre (its texels unchanged,
// written as a float EXR, repeating) covers the plane, magnified, so the GPU reads level 0 as
// the reference does — the reference is the level-0 surface; a minified view would compare a
// mip level with it. Errors in the image's own texels; at grazing, relief and pom must beat
// steep, steep the one-lookup methods, and relief stay within a texel at the 95th percentile;
// relief through its max-mip quadtree (relief_accel = "quadtree") within a texel at the 95th
// percentile at both angles (kQuadtreeP95) and no worse than relief beyond kQuadtreeSlack (mean).
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "tests/conformance/parallax_reference.h"

#include <map>

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxAssets : public GpuTest {};

// Each method: its label, technique and extra material keys. "relief quadtree" is relief's
// accelerated search; "pom 48 (peer)" the peer's method (issue 24: the parallaxmapping sample's
// POM, 48 fixed layers and one linear interpolation, which texel-bench-peer times); "pom 16+2"
// a third of its layers and two false-position steps after the secant (pom_refine: issue 24's
// stretch, fewer steps at the same error), also timed there.
struct Method {
    const char* label;
    const char* technique;
    const char* keys;
};
const Method kMethods[] = {
    {"parallax", "parallax", ""},
    {"parallax-limited", "parallax-limited", ""},
    {"steep", "steep", ""},
    {"pom", "pom", ""},
    {"pom 48 (peer)", "pom", "parallax_steps = 48\nparallax_min_steps = 48\n"},
    {"pom 16+2", "pom", "parallax_steps = 16\nparallax_min_steps = 16\npom_refine = 2\n"},
    // The same from the last layer above the max-mip bound of the ray's path (pom_accel).
    {"pom 16+2 max", "pom",
     "parallax_steps = 16\nparallax_min_steps = 16\npom_refine = 2\npom_accel = \"max\"\n"},
    // Fewer layers where the view is steep: mix(16, 8, cos view), then two steps.
    {"pom 16..8+2", "pom", "parallax_steps = 16\nparallax_min_steps = 8\npom_refine = 2\n"},
    {"pom 12..6+2", "pom", "parallax_steps = 12\nparallax_min_steps = 6\npom_refine = 2\n"},
    {"relief", "relief", ""},
    {"relief quadtree", "relief", "relief_accel = \"quadtree\"\n"},
};
// The quadtree's hit may be worse than relief's by this (mean, texels): measured better or equal
// at every row (BENCHMARKS.md); and its 95th percentile, measured at most 0.002.
constexpr double kQuadtreeSlack = 0.005;
constexpr double kQuadtreeP95 = 0.02;

// `fullOrder`: also steep < parallax, parallax-limited. Not asserted on castell_wall's centre
// crop: it is smooth at this depth, and steep's layers (its error is half a layer) are then
// coarser than one Kaneko lookup (measured 0.12 vs 0.05 texel at 70 degrees).
void checkImage(Context& ctx, Allocator& allocator, const char* label,
                const std::filesystem::path& file, bool fullOrder) {
    LoadOptions options;
    options.colorSpace = ColorSpace::Linear;
    options.fileIsSRGB = false;
    options.type = PixelType::F32;
    options.channels = 1; // the red channel, as the upload reads a height map
    const ImageData image = loadImage(file, options);
    constexpr uint32_t kCrop = 20;
    ImageData crop = ImageData::make(kCrop, kCrop, 1, PixelType::F32, ColorSpace::Linear);
    const uint32_t x0 = image.width / 2 - kCrop / 2, y0 = image.height / 2 - kCrop / 2;
    std::vector<float> texels;
    for (uint32_t y = 0; y < kCrop; ++y)
        for (uint32_t x = 0; x < kCrop; ++x) {
            const float v = image.data<float>()[(y0 + y) * image.width + x0 + x];
            crop.data<float>()[y * kCrop + x] = v;
            texels.push_back(v);
        }
    const std::filesystem::path cropFile =
        testOutputDir() / (std::string("parallax_crop_") + label + ".exr");
    saveImage(cropFile, crop);
    const ref::HeightFunction h = ref::bilinearHeight(texels, int(kCrop), int(kCrop));
    const double texelsPerTile = double(kCrop);
    for (double degrees : {20.0, 70.0}) {
        View view;
        view.degrees = degrees;
        view.height = cropFile.string();
        view.uvScale = 1.0;     // the crop's 20 texels across the plane
        view.heightScale = 0.3; // 3 texels deep (the plane: 10 texels per unit)
        const Scene scene =
            loadSceneText(planeScene(view, "relief", ""), "parallax_asset_ref", testOutputDir());
        const std::vector<PixelRef> pixels =
            referencePixels(scene, surfaceOf(view, h, 0.25 / texelsPerTile), view.uvScale);
        ASSERT_GT(pixels.size(), 4000u);
        std::map<std::string, Errors> errors;
        for (const Method& method : kMethods) {
            const char* m = method.label;
            const std::string technique = method.technique, key = method.keys;
            const Scene hit =
                loadSceneText(planeScene(view, technique, key + "parallax_view = \"hit\""),
                              "parallax_asset_hit", testOutputDir());
            const Scene albedo =
                loadSceneText(planeScene(view, technique, key + "parallax_view = \"albedo\""),
                              "parallax_asset_albedo", testOutputDir());
            errors[m] = measure(pixels, renderHdr(ctx, allocator, hit),
                                renderHdr(ctx, allocator, albedo), texelsPerTile);
            const Errors& e = errors[m];
            std::printf("[ measured ] %-8s %2.0f deg %-17s  uv error mean %7.3f  p95 %7.3f "
                        "texels  height error %.5f  albedo RMSE %.4f  (%zu px)\n",
                        label, degrees, m, e.meanTexels, e.p95Texels, e.depthMean, e.rmse,
                        e.pixels);
        }
        {
            SCOPED_TRACE(std::string(label) + " " + std::to_string(int(degrees)) + " quadtree");
            const Errors& q = errors["relief quadtree"];
            EXPECT_GT(q.pixels, pixels.size() * 99 / 100);
            EXPECT_LE(q.meanTexels, errors["relief"].meanTexels + kQuadtreeSlack);
            EXPECT_LE(q.p95Texels, kQuadtreeP95);
        }
        {
            // Issue 24: a third of the peer's layers with two false-position steps, at least as
            // accurate as its 48 layers, to a thousandth of a texel (below the read-back's
            // resolution of these offsets).
            SCOPED_TRACE(std::string(label) + " " + std::to_string(int(degrees)) + " pom 16+2");
            const Errors& peer = errors["pom 48 (peer)"];
            for (const char* fewer : {"pom 16+2", "pom 16+2 max", "pom 16..8+2"}) {
                EXPECT_LE(errors[fewer].meanTexels, peer.meanTexels + 1e-3) << fewer;
                EXPECT_LE(errors[fewer].p95Texels, peer.p95Texels + 1e-3) << fewer;
            }
        }
        if (degrees < 45.0) continue;
        SCOPED_TRACE(std::string(label) + " at grazing");
        EXPECT_LT(errors["relief"].meanTexels, errors["steep"].meanTexels);
        EXPECT_LT(errors["pom"].meanTexels, errors["steep"].meanTexels);
        if (fullOrder) {
            EXPECT_LT(errors["steep"].meanTexels, errors["parallax"].meanTexels);
            EXPECT_LT(errors["steep"].meanTexels, errors["parallax-limited"].meanTexels);
        }
        EXPECT_LE(errors["relief"].p95Texels, 1.0);
        // Magnified (level 0 for both), the peer's 48 layers are as accurate as relief's 24 + 6
        // halvings and its quadtree: all within a thousandth of a texel at grazing (measured
        // 0.000-0.001 texel, printed above), far below what the 8-bit albedo shows.
        EXPECT_LE(errors["relief quadtree"].meanTexels, errors["pom 48 (peer)"].meanTexels + 1e-3);
        EXPECT_LE(errors["relief"].meanTexels, errors["pom 48 (peer)"].meanTexels + 1e-3);
    }
}

TEST_F(ParallaxAssets, RockwallHeightAgainstExactTrace) {
    TEXEL_REQUIRE_ASSETS();
    checkImage(ctx(), allocator(), "rockwall", assetsDir() / "rockwall" / "rockwall_height.bmp",
               true);
}

TEST_F(ParallaxAssets, CastellWallHeightAgainstExactTrace) {
    TEXEL_REQUIRE_ASSETS();
    checkImage(ctx(), allocator(), "castell",
               assetsDir() / "castell_wall" / "castell_wall_gk_v01_hm.jpg", false);
}

// The built-in scenes parallax-wall and relief-rockwall (the README's pictures, assets: paths)
// render validation-clean at a quarter of their size, the relief covering the middle of the
// image.
TEST_F(ParallaxAssets, BuiltinScenesRender) {
    TEXEL_REQUIRE_ASSETS();
    for (const char* name : {"parallax-wall", "relief-rockwall"}) {
        const Scene full = loadScene(name, {});
        const Scene scene =
            loadScene(name, {"output.width=" + std::to_string(full.output.width / 4),
                             "output.height=" + std::to_string(full.output.height / 4)});
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData image = renderer.render().display;
        // The centre pixel is the relief, not the background.
        const uint8_t* c =
            image.data<uint8_t>() + ((image.height / 2) * image.width + image.width / 2) * 4;
        const uint8_t* b = image.data<uint8_t>();
        EXPECT_TRUE(c[0] != b[0] || c[1] != b[1] || c[2] != b[2]) << name;
    }
}

} // namespace
} // namespace texel::test
