// The parallax family (parallax, parallax-limited, steep, pom, relief) against the exact CPU
// ray-heightfield reference (engine/reference/height_trace.h), on a plane carrying the built-in
// sine and box fields, near the normal (20 degrees) and at a grazing 70 degrees. Per method:
// the texture-coordinate error of the hit (the `hit` view: s - s0) in texels (1/256 of a tile
// for the built-in fields), mean and 95th percentile, the error of the hit's height, and the
// RMSE of the unlit base texture at the hit (the `albedo` view, a checker) against the
// reference's texture at its hit. Asserted: at grazing, relief <= pom < steep < parallax-limited
// and parallax (mean error), and relief within a texel at the 95th percentile; relief through
// its max-mip quadtree (relief_accel = "quadtree", the function's bilinear surface on a 256^2
// grid) at both angles within a texel at the 95th percentile and no worse than relief beyond
// kQuadtreeSlack (mean).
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
// How much worse (mean, texels) the quadtree's hit may be than relief's: measured TBD.
constexpr double kQuadtreeSlack = 0.05;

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
            EXPECT_LE(errors[kQuadtree].p95Texels, 1.0);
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
