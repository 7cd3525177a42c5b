// The fur's coverage (passes/fur) on lavapipe against CPU references written from its model
// (fur_reference.h), not from its shaders:
//  - one shell at a time over a flat patch seen from above covers the fraction of the picture
//    that the strand statistics predict at that height, thinning toward the tips;
//  - variable length: with a length map 0 on the upper half, the upper silhouette is the bare
//    sphere's (CPU analytic) and the lower one extends by the fur's length;
//  - fins: they thicken the outline and leave the inside of it untouched, and follow the
//    strands' gravity curve.
#include "engine/io/save_image.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/fur_reference.h"
#include "tests/conformance/fur_scenes.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace texel::test {
namespace {

// A 6 x 6 patch of fur seen straight down from 2 units, unlit (ambient 1, white, no occlusion):
// a pixel's red is the shells' coverage there.
std::string patchFromAbove() {
    return R"(
[camera]
position = [0.0, 2.0, 0.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
fov = 45
[[mesh]]
shape = "plane"
scale = [3.0, 1.0, 3.0]
)" + unlitFurMaterial("shells = 8\nfur_length = 0.1\nfur_density = 128\n") +
           blackOutput(256, 256);
}

TEST_F(Fur, EachShellCoversWhatTheStrandStatisticsPredict) {
    const FurStrandModel model; // the declared defaults: thickness 0.7, taper 0.8, variation 0.3
    const int shells = 8;
    double previous = 1.0;
    for (int k = 1; k <= shells; ++k) {
        const Scene scene = furScene(patchFromAbove(), "fur_coverage",
                                     {"mesh.0.material.fur_single_shell=" + std::to_string(k)});
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const double measured = meanRed(hdr);
        const double h = double(k) / shells;
        const CoverageStats expected = expectedShellCoverage(model, h);
        // The strands in view: the view's width at the shell's distance, in cells (128 over 6).
        const double width = 2.0 * (2.0 - 0.1 * h) * std::tan(glm::radians(22.5));
        const double cells = std::pow(width * 128.0 / 6.0, 2.0);
        // Three standard errors of the mean over that many hashed strands, plus 0.01 for the
        // one-pixel edge ramp's discretization of ~2-pixel discs.
        const double tolerance = 3.0 * std::sqrt(expected.variance / cells) + 0.01;
        std::printf("[ measured ] shell %d (h %.3f): coverage %.4f, expected %.4f, error %+.4f "
                    "(tolerance %.4f, %.0f strands)\n",
                    k, h, measured, expected.mean, measured - expected.mean, tolerance, cells);
        EXPECT_NEAR(measured, expected.mean, tolerance) << "shell " << k;
        EXPECT_LT(measured, previous) << "shell " << k << " should be thinner than the one below";
        previous = measured;
    }
}

TEST_F(Fur, ALengthMapOfZeroLeavesTheBareSilhouette) {
    // v < 0.5 (the image's top half, the sphere's northern half: v = 0 is its +Y pole) bald.
    // The map repeats like every texture, so at v = 0 (the fins' roots at the pole) it blends
    // row 0 with the last row: that row is bald too (a bald spot at the south pole, which the
    // furry half's outline does not reach).
    ImageData map = ImageData::make(64, 64, 1, PixelType::U8, ColorSpace::Linear);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x)
            map.data<uint8_t>()[y * 64 + x] = y < 32 || y == 63 ? 0 : 255;
    const std::filesystem::path file = testOutputDir() / "fur_half_length.png";
    saveImage(file, map);
    const Scene scene = furScene(lengthMapScene(file.string()), "fur_length_map");
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const double radius = 0.5, outer = 0.65;
    // World size of a pixel at the sphere's distance.
    const double pixel = 2.0 * 6.0 * std::tan(glm::radians(7.5)) / hdr.height;
    double baldMax = 0, furMax = 0;
    uint32_t baseMissing = 0, baseSeen = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x) {
            const Ray ray = pixelRay(scene.camera, hdr.width, hdr.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            const double along = glm::dot(-o, d);
            const glm::dvec3 closest = o + along * d;
            const double distance = glm::length(closest); // from the sphere's centre
            // Leave out the band around the equator, where the map's edge is.
            if (std::abs(closest.y) < 0.2) continue;
            const bool covered = hdrTexel(hdr, x, y).r > 0.05;
            if (closest.y > 0) {
                if (distance < radius - pixel) ++baseSeen, baseMissing += !covered;
                if (covered) baldMax = std::max(baldMax, distance);
            } else if (covered) {
                furMax = std::max(furMax, distance);
            }
        }
    const double baldPx = (baldMax - radius) / pixel, furPx = (furMax - outer) / pixel;
    std::printf("[ measured ] bald half: silhouette %+.2f px from the bare sphere's (%u of %u "
                "inner pixels covered); furry half: %+.2f px from the fur's outer shell, which "
                "is %.1f px beyond the bare sphere (tolerance 1.5 px each)\n",
                baldPx, baseSeen - baseMissing, baseSeen, furPx, (outer - radius) / pixel);
    EXPECT_GT(baseSeen, 1000u);
    EXPECT_EQ(baseMissing, 0u);
    EXPECT_NEAR(baldPx, 0.0, 1.5);
    EXPECT_NEAR(furPx, 0.0, 1.5);
}

// Fins stand only near the silhouette: with few shells, turning them on covers more of the ring
// between the bare sphere and the fur's outer shell, and leaves every pixel well inside the outline
// (the surface turned more than ~35 degrees to the eye) as it was.
TEST_F(Fur, FinsThickenTheOutlineOnly) {
    const auto render = [&](bool fins) {
        return renderHdr(
            ctx(), allocator(),
            furScene(lengthMapScene("none"), "fur_fins",
                     {"mesh.0.material.shells=4",
                      std::string("mesh.0.material.fur_fins=") + (fins ? "true" : "false")}));
    };
    const ImageData with = render(true), without = render(false);
    const Scene scene = furScene(lengthMapScene("none"), "fur_fins");
    double ringWith = 0, ringWithout = 0;
    uint32_t ring = 0, inside = 0, insideChanged = 0;
    for (uint32_t y = 0; y < with.height; ++y)
        for (uint32_t x = 0; x < with.width; ++x) {
            const Ray ray = pixelRay(scene.camera, with.width, with.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            const double distance = glm::length(o + glm::dot(-o, d) * d);
            const size_t at = (size_t(y) * with.width + x) * with.pixelSize();
            if (distance < 0.5 * 0.8) {
                ++inside;
                insideChanged +=
                    std::memcmp(&with.bytes[at], &without.bytes[at], with.pixelSize()) != 0;
            } else if (distance > 0.5 && distance < 0.65) {
                ++ring;
                ringWith += hdrTexel(with, x, y).r, ringWithout += hdrTexel(without, x, y).r;
            }
        }
    std::printf("[ measured ] 4 shells: the outline's ring covered %.3f with fins, %.3f without; "
                "%u of %u pixels inside changed\n",
                ringWith / ring, ringWithout / ring, insideChanged, inside);
    EXPECT_EQ(insideChanged, 0u);
    EXPECT_GT(ringWith, ringWithout * 1.1);
}

// Fins follow the strands' gravity curve: a thin wall facing +Z (2 units tall, fur 0.3 long,
// gravity 1, exponent 2) seen exactly from the side (+X), far away and with a narrow view, so
// its fins (their edges run up the wall, facing the eye) are seen face-on and the shells
// edge-on. Strands as thick as their cells and all full length: a fin is an opaque ribbon, its
// top edge the curve of the root at the wall's top, y = 1 - L g (z / L)^2 at depth z = L h
// (strand_curve.inc's P(h)), in fin.geom.glsl's 4 straight pieces. A straight fin's top (root
// to tip) would be 1 - L g (z / L).
TEST_F(Fur, FinsFollowTheGravityCurve) {
    const std::string wall = R"(
[camera]
position = [20.0, 0.85, 0.15]
target = [0.0, 0.85, 0.15]
fov = 1.3
[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
scale = [0.02, 1.0, 1.0]
)" + unlitFurMaterial(R"(shells = 2
fur_length = 0.3
fur_density = 64
fur_thickness = 1.0
fur_taper = 0.0
fur_length_variation = 0.0
fur_gravity = 1.0
fur_gravity_exponent = 2.0
fur_fin_opacity = 1.0
)") + blackOutput(128, 128);
    const Scene scene = furScene(wall, "fur_fin_curve");
    const ImageData with = renderHdr(ctx(), allocator(), scene);
    const ImageData without = renderHdr(
        ctx(), allocator(), furScene(wall, "fur_fin_curve", {"mesh.0.material.fur_fins=false"}));
    const double length = 0.3, gravity = 1.0;
    const double pixel = 2.0 * 20.0 * std::tan(glm::radians(0.65)) / with.height; // world units
    double worst = 0, curve = 0, chord = 0;
    uint32_t columns = 0;
    for (uint32_t x = 0; x < with.width; ++x) {
        // The top of the fins in this column: the first pixel from the top they cover.
        for (uint32_t y = 0; y < with.height; ++y) {
            if (hdrTexel(with, x, y).r - hdrTexel(without, x, y).r < 0.25) continue;
            const Ray ray = pixelRay(scene.camera, with.width, with.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            const glm::dvec3 p = o + (-o.x / d.x) * d; // on the wall's plane x = 0
            const double h = p.z / length;
            if (h > 0.1 && h < 0.9) {
                // fin.geom.glsl's 4 straight pieces of the curve: h^2 between the pieces' ends.
                const double j = std::floor(h * 4.0), h0 = j / 4.0, h1 = (j + 1.0) / 4.0;
                const double pieces = h0 * h0 + (h - h0) / (h1 - h0) * (h1 * h1 - h0 * h0);
                worst = std::max(worst, std::abs(p.y - (1.0 - length * gravity * pieces)) / pixel);
                curve = std::max(curve, std::abs(p.y - (1.0 - length * gravity * h * h)) / pixel);
                chord = std::max(chord, length * gravity * (h - h * h) / pixel);
                ++columns;
            }
            break;
        }
    }
    std::printf("[ measured ] fins' top edge over %u columns: worst %.2f px from the curve's 4 "
                "straight pieces (tolerance 1.5 px), %.2f px from the smooth curve (the pieces "
                "stray 1/64 L g = %.2f px); a straight fin's would be up to %.1f px off\n",
                columns, worst, curve, length * gravity / 64.0 / pixel, chord);
    EXPECT_GT(columns, 60u);
    EXPECT_LT(worst, 1.5);
    EXPECT_GT(chord, 10.0);
}

} // namespace
} // namespace texel::test
