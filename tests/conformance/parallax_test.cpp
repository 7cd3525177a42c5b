// The parallax family (parallax, parallax-limited, steep, pom, relief) against the exact CPU
// ray-heightfield reference (engine/reference/height_trace.h), on a plane carrying the built-in
// sine and box fields, near the normal (20 degrees) and at a grazing 70 degrees. Per method:
// the texture-coordinate error of the hit (the `hit` view: s - s0) in texels (1/256 of a tile
// for the built-in fields), mean and 95th percentile, the error of the hit's height, and the
// RMSE of the unlit base texture at the hit (the `albedo` view, a checker) against the
// reference's texture at its hit. Asserted: at grazing, relief <= pom < steep < parallax-limited
// and parallax (mean error), and relief within a texel at the 95th percentile; relief through
// its max-mip quadtree (relief_accel = "quadtree", the function's bilinear surface on a 256^2
// grid) at both angles within kQuadtreeP95 at the 95th percentile and no worse than relief beyond
// kQuadtreeSlack (mean).
#include "engine/io/save_image.h"
#include "tests/conformance/parallax_reference.h"

#include <map>

namespace texel::test {
namespace {

using namespace parallax;

class Parallax : public GpuTest {};

constexpr double kTexelsPerTile = 256.0;
// The hit view's resolution: half floats keep 11 bits of s - s0 (offsets up to ~0.3 tiles).
constexpr double kReadbackTexels = 0.05;
const char* const kMethods[] = {"parallax", "parallax-limited", "steep", "pom", "relief"};
// Relief's accelerated search: not a technique, relief with one key.
const char* const kQuadtree = "relief quadtree";
const char* const kQuadtreeKey = "relief_accel = \"quadtree\"\n";
// The quadtree's hit may be worse than relief's by this (mean, texels): measured better at every
// row (BENCHMARKS.md), this is the read-back's rounding.
constexpr double kQuadtreeSlack = 0.005;
// Its 95th percentile on these fields: measured at most 0.033 (box, 70 degrees).
constexpr double kQuadtreeP95 = 0.06;

Errors measureMethod(Context& ctx, Allocator& allocator, const View& view,
                     const std::string& technique, const std::vector<PixelRef>& pixels,
                     const std::string& extra, double texelsPerTile) {
    const Scene hitScene =
        loadSceneText(planeScene(view, technique, "parallax_view = \"hit\"\n" + extra),
                      "parallax_hit", testOutputDir());
    const Scene albedoScene =
        loadSceneText(planeScene(view, technique, "parallax_view = \"albedo\"\n" + extra),
                      "parallax_albedo", testOutputDir());
    return measure(pixels, renderHdr(ctx, allocator, hitScene),
                   renderHdr(ctx, allocator, albedoScene), texelsPerTile);
}

void printRow(const char* field, const View& view, const std::string& method, const Errors& e) {
    std::printf("[ measured ] %-5s %2.0f deg %-16s  uv error mean %7.3f  p95 %7.3f texels  "
                "height error %.5f  albedo RMSE %.4f  (%zu px)\n",
                field, view.degrees, method.c_str(), e.meanTexels, e.p95Texels, e.depthMean, e.rmse,
                e.pixels);
}

void checkField(Context& ctx, Allocator& allocator, const char* field) {
    for (double degrees : {20.0, 70.0}) {
        View view;
        view.degrees = degrees;
        view.height = field;
        const Scene scene =
            loadSceneText(planeScene(view, "relief", ""), "parallax_ref", testOutputDir());
        const std::vector<PixelRef> pixels = referencePixels(
            scene, surfaceOf(view, ref::builtinHeight(field), 1.0 / 1024.0), view.uvScale);
        ASSERT_GT(pixels.size(), 4000u);
        std::map<std::string, Errors> errors;
        for (const char* m : kMethods) {
            errors[m] = measureMethod(ctx, allocator, view, m, pixels, "", kTexelsPerTile);
            printRow(field, view, m, errors[m]);
            EXPECT_GT(errors[m].pixels, pixels.size() * 99 / 100) << m;
        }
        errors[kQuadtree] =
            measureMethod(ctx, allocator, view, "relief", pixels, kQuadtreeKey, kTexelsPerTile);
        printRow(field, view, kQuadtree, errors[kQuadtree]);
        {
            SCOPED_TRACE(std::string(field) + " " + std::to_string(int(degrees)) + " quadtree");
            EXPECT_GT(errors[kQuadtree].pixels, pixels.size() * 99 / 100);
            EXPECT_LE(errors[kQuadtree].meanTexels, errors["relief"].meanTexels + kQuadtreeSlack);
            EXPECT_LE(errors[kQuadtree].p95Texels, kQuadtreeP95);
        }
        if (degrees < 45.0) continue;
        SCOPED_TRACE(std::string(field) + " at grazing");
        // Both are at the read-back's resolution here (s - s0 in half floats: 2^-11 of offsets
        // up to ~0.3 tiles, 0.04 texel): relief may not be worse than pom beyond it.
        EXPECT_LE(errors["relief"].meanTexels, errors["pom"].meanTexels + kReadbackTexels);
        EXPECT_LT(errors["pom"].meanTexels, errors["steep"].meanTexels);
        EXPECT_LT(errors["steep"].meanTexels, errors["parallax-limited"].meanTexels);
        EXPECT_LT(errors["steep"].meanTexels, errors["parallax"].meanTexels);
        EXPECT_LE(errors["relief"].p95Texels, 1.0);
    }
}

TEST_F(Parallax, SineFieldErrorsAgainstExactTrace) {
    checkField(ctx(), allocator(), "sine");
}

TEST_F(Parallax, BoxFieldErrorsAgainstExactTrace) {
    checkField(ctx(), allocator(), "box");
}

// Thin features: one-texel ridges (h = 1 on every 4th row of a 16^2 image, 0 elsewhere: the
// bilinear surface a tent two texels wide) across the ray's path at 70 degrees, carved 16
// texels deep, magnified so that relief reads level 0 as the reference does. Relief's 24 layers
// step ~1.8 texels along the plane and jump ridges' tips (its hit lands on a later ridge); the
// quadtree bounds every cell, so it may miss none: its 95th percentile within 0.02 texel, and
// under 0.1 % of pixels off by over a texel. The reference marches in 1/160 texel here (a ray
// through a ridge's tip is inside it for ~0.01 texel, which its usual 1/32 jumps) and still
// jumps the thinnest tips: a hit on the surface before the reference's is not counted off.
TEST_F(Parallax, QuadtreeKeepsThinRidgesReliefSteps) {
    constexpr uint32_t kTexels = 16;
    ImageData image = ImageData::make(kTexels, kTexels, 1, PixelType::F32, ColorSpace::Linear);
    std::vector<float> texels;
    for (uint32_t y = 0; y < kTexels; ++y)
        for (uint32_t x = 0; x < kTexels; ++x) {
            texels.push_back(y % 4 == 0 ? 1.0f : 0.0f);
            image.data<float>()[y * kTexels + x] = texels.back();
        }
    const std::filesystem::path file = testOutputDir() / "parallax_ridges.exr";
    saveImage(file, image);
    View view;
    view.degrees = 70.0;
    view.height = file.string();
    view.uvScale = 1.0;
    view.heightScale = 2.0; // 8 texels per unit: 16 texels deep
    view.heightBias = -1.0;
    const Scene scene = loadSceneText(planeScene(view, "relief", ""), "parallax_ridges_ref",
                                      testOutputDir());
    const ref::HeightFunction field = ref::bilinearHeight(texels, int(kTexels), int(kTexels));
    const std::vector<PixelRef> pixels =
        referencePixels(scene, surfaceOf(view, field, 0.05 / kTexels), view.uvScale);
    ASSERT_GT(pixels.size(), 4000u);
    // Pixels whose hit is off by more than a texel, but for a hit on the surface before the
    // reference's: a ray through a ridge's very tip, inside it for less than the reference's
    // march step (76 pixels for the quadtree, checked one by one when it was written).
    auto far = [&](const std::string& extra) {
        const Scene s = loadSceneText(planeScene(view, "relief", "parallax_view = \"hit\"\n" +
                                                                     extra),
                                      "parallax_ridges", testOutputDir());
        const ImageData hit = renderHdr(ctx(), allocator(), s);
        size_t n = 0;
        for (const PixelRef& p : pixels) {
            const glm::dvec4 h = texelOf(hit, p.x, p.y);
            const glm::dvec2 offset(h.x, h.y);
            if (glm::length(offset - (p.hit.s - p.s0)) * kTexels <= 1.0) continue;
            const double f = view.heightScale * (field(p.s0 + offset) + view.heightBias);
            const bool earlierOnSurface = std::abs(h.z - f) < 1e-3 * view.heightScale &&
                                          glm::length(offset) < glm::length(p.hit.s - p.s0);
            n += !earlierOnSurface;
        }
        return n;
    };
    const Errors relief = measureMethod(ctx(), allocator(), view, "relief", pixels, "", kTexels);
    const Errors quadtree =
        measureMethod(ctx(), allocator(), view, "relief", pixels, kQuadtreeKey, kTexels);
    const size_t reliefFar = far(""), quadtreeFar = far(kQuadtreeKey);
    printRow("ridge", view, "relief", relief);
    printRow("ridge", view, kQuadtree, quadtree);
    // What relief needs for it (not asserted): the layers' step must be under a ridge's width.
    for (const char* steps : {"96", "256"})
        printRow("ridge", view, std::string("relief ") + steps + " + 6",
                 measureMethod(ctx(), allocator(), view, "relief", pixels,
                               std::string("parallax_steps = ") + steps + "\n", kTexels));
    std::printf("[ measured ] ridges 70 deg: off by > 1 texel, relief %zu px, quadtree %zu px of "
                "%zu\n",
                reliefFar, quadtreeFar, pixels.size());
    EXPECT_LE(quadtree.p95Texels, 0.02); // measured 0.002 (mean 0.06: tips), relief 32 (mean 12)
    EXPECT_LE(quadtreeFar, pixels.size() / 1000); // measured 0 of 4683; relief 4318
    EXPECT_LE(quadtreeFar, reliefFar);
    EXPECT_LE(quadtree.meanTexels, relief.meanTexels + kQuadtreeSlack);
}

} // namespace
} // namespace texel::test

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxShadow : public GpuTest {};

// Hard self-shadowing of pom and relief against the reference's occlusion test from its own
// hit toward the light (engine/reference/height_trace.h): the fraction of pixels that disagree.
// Disagreement is expected only where the shadow ray grazes a ridge (the boundary), so the rate
// is small but not zero: each GPU shadow ray starts at the method's hit and takes
// parallax_shadow_steps samples.
TEST_F(ParallaxShadow, HardShadowsMatchReferenceOcclusion) {
    // A low light (20 degrees above the plane, from +x), so the fields shadow themselves.
    const glm::dvec3 travels = glm::normalize(glm::dvec3(-0.94, -0.34, 0.0));
    const glm::dvec3 toLight = -travels;
    for (const char* field : {"sine", "box"})
        for (double degrees : {20.0, 70.0}) {
            View view;
            view.degrees = degrees;
            view.height = field;
            view.lightDirection = travels;
            const Scene scene =
                loadSceneText(planeScene(view, "relief", ""), "parallax_ref", testOutputDir());
            const ref::HeightSurface surface =
                surfaceOf(view, ref::builtinHeight(field), 1.0 / 1024.0);
            const std::vector<PixelRef> pixels = referencePixels(scene, surface, view.uvScale);
            std::vector<bool> occluded;
            size_t shadowed = 0;
            for (const PixelRef& p : pixels) {
                occluded.push_back(ref::heightOccluded(surface, p.hit.position, toLight));
                shadowed += occluded.back();
            }
            for (const char* m : {"pom", "relief"}) {
                const Scene s = loadSceneText(
                    planeScene(view, m,
                               "parallax_view = \"shadow\"\nparallax_shadow = \"hard\"\n"
                               "parallax_shadow_steps = 32"),
                    "parallax_shadow", testOutputDir());
                const ImageData hdr = renderHdr(ctx(), allocator(), s);
                size_t wrong = 0;
                for (size_t i = 0; i < pixels.size(); ++i) {
                    const bool gpu = texelOf(hdr, pixels[i].x, pixels[i].y).r < 0.5;
                    wrong += gpu != occluded[i];
                }
                const double rate = double(wrong) / double(pixels.size());
                std::printf("[ measured ] %-5s %2.0f deg %-6s hard self-shadow: %zu of %zu px "
                            "shadowed in the reference, mismatch %.2f %%\n",
                            field, degrees, m, shadowed, pixels.size(), 100.0 * rate);
                EXPECT_LT(rate, 0.03) << field << " " << degrees << " " << m;
            }
        }
}

} // namespace
} // namespace texel::test
