// filter = sat against the CPU box average, and the exact-footprint reference's own checks.
//
// FilterSat: a tiled random texture on a quad facing the camera, so the uv derivatives are the
// same at every pixel and the CPU knows the footprint box exactly: w = |duv/dx| + |duv/dy| texels
// per axis (at least 1). The CPU averages the texels (decoded to linear) over that box by exact
// clipping (engine/reference/exact_footprint.h, no SAT involved). Three minifications: boxes
// inside one tile, boxes crossing the tile edges (repeat wrapping must split them, not clamp),
// and boxes wider than the whole texture; plus magnification (a one-texel box: bilinear).
#include "engine/io/color.h"
#include "engine/io/save_image.h"
#include "engine/reference/exact_footprint.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/filter_reference.h"
#include "tests/conformance/quad_scene.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"

#include <cstdio>
#include <random>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;
constexpr uint32_t kTexels = 16;

ImageData randomTexture(uint32_t size, uint32_t seed) {
    ImageData img = ImageData::make(size, size, 4, PixelType::U8, ColorSpace::SRGB);
    std::mt19937 rng(seed);
    for (size_t i = 0; i < img.bytes.size(); ++i)
        img.bytes[i] = std::byte(i % 4 == 3 ? 255 : rng() % 256);
    return img;
}

// --- the CPU reference itself ------------------------------------------------------------------

TEST(FilterExactReference, AlignedBoxIsTheTexelMean) {
    const ref::PeriodicTexels tex = ref::texelsOfImage(randomTexture(8, 3));
    glm::dvec3 mean(0);
    for (int y = 2; y < 5; ++y)
        for (int x = 1; x < 7; ++x)
            mean += tex.at(x, y);
    mean /= 18.0;
    const glm::dvec3 box = ref::boxAverage(tex, {1, 2}, {7, 5});
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(box[k], mean[k], 1e-12);
    // Repeat: the same box one period (8 texels) to the left and up, and one straddling the edge.
    const glm::dvec3 shifted = ref::boxAverage(tex, {-7, -6}, {-1, -3});
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(shifted[k], mean[k], 1e-12);
}

TEST(FilterExactReference, QuadrilateralMatchesDenseSupersampling) {
    // A skewed quadrilateral over a random texture, against a 2000 x 2000 midpoint sum over its
    // bilinear parametrization weighted by |det J| (converges to the same integral).
    const ref::PeriodicTexels tex = ref::texelsOfImage(randomTexture(8, 5));
    const glm::dvec2 q[4] = {{0.3, 0.2}, {6.7, 1.1}, {9.4, 5.3}, {-1.2, 3.9}};
    const glm::dvec3 exact = ref::polygonAverage(tex, q);
    glm::dvec3 sum(0);
    double weights = 0;
    const int n = 2000;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double s = (i + 0.5) / n, t = (j + 0.5) / n;
            const glm::dvec2 p = glm::mix(glm::mix(q[0], q[1], s), glm::mix(q[3], q[2], s), t);
            const glm::dvec2 ds = glm::mix(q[1] - q[0], q[2] - q[3], t),
                             dt = glm::mix(q[3] - q[0], q[2] - q[1], s);
            const double w = std::abs(ds.x * dt.y - ds.y * dt.x);
            sum += w * tex.at(int64_t(std::floor(p.x)), int64_t(std::floor(p.y)));
            weights += w;
        }
    const glm::dvec3 dense = sum / weights;
    double worst = 0;
    for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(dense[k] - exact[k]));
    std::printf("[ measured ] exact polygon average vs 4M-sample supersampling: max diff %.2e "
                "(tolerance 1e-3)\n",
                worst);
    EXPECT_LT(worst, 1e-3);
    EXPECT_NEAR(ref::polygonArea(q), weights / (double(n) * n), 1e-6);
}

TEST(FilterExactReference, LargeFootprintOverCheckerIsTheMean) {
    // Whole periods of the checker: exactly half light, half dark.
    const ref::PeriodicTexels tex = ref::checkerTexels();
    const glm::dvec2 q[4] = {{0, 0}, {40, 0}, {40, 6}, {0, 6}};
    const glm::dvec3 avg = ref::polygonAverage(tex, q);
    EXPECT_NEAR(avg.x, 0.5 * (tex.texels[0].x + tex.texels[1].x), 1e-12);
}

// --- the GPU sat filter --------------------------------------------------------------------------

struct SatCase {
    const char* name;
    float uvScale; // tiles across the quad
};

class FilterSat : public GpuTest, public ::testing::WithParamInterface<SatCase> {};

// ~78 pixels per tile at uv_scale 1 (magnified ~5x); 13 tiles: ~2.7 texels a pixel, boxes
// cross tile edges everywhere; 90: ~18.5 texels a pixel, more than the 16-texel period.
INSTANTIATE_TEST_SUITE_P(Footprints, FilterSat,
                         ::testing::Values(SatCase{"magnified", 1.0f}, SatCase{"minified", 13.0f},
                                           SatCase{"wider_than_texture", 90.0f}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_P(FilterSat, MatchesBoxAverageOfLinearTexels) {
    const SatCase c = GetParam();
    const ImageData texture = randomTexture(kTexels, 11);
    const std::filesystem::path texPath =
        testOutputDir() / (std::string("filter_sat_texture_") + c.name + ".png");
    saveImage(texPath, texture);
    const ref::PeriodicTexels texels = ref::texelsOfImage(texture);
    {
        const std::string scale = std::to_string(c.uvScale);
        const std::string toml = facingQuadScene(
            texPath.string(), "filter = \"sat\"\nuv_scale = [" + scale + ", " + scale + "]");
        Scene scene = loadSceneText(toml, "filter_sat", testOutputDir());
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;

        // rotateX(90) puts the plane in z = 0 with world x = u - 1/2, y = -(v - 1/2) (size 1).
        auto uvAt = [&](double px, double py) {
            glm::dvec3 o, d;
            cornerRay(scene.camera, kSize, kSize, px, py, o, d);
            const glm::dvec3 p = o + (-o.z / d.z) * d;
            return glm::dvec2(p.x + 0.5, -p.y + 0.5);
        };
        ImageData reference = ImageData::make(kSize, kSize, 4, PixelType::U8, ColorSpace::SRGB);
        ImageData mask = ImageData::make(kSize, kSize, 1, PixelType::U8, ColorSpace::Linear);
        const glm::dvec2 duvdx = uvAt(1.5, 0.5) - uvAt(0.5, 0.5),
                         duvdy = uvAt(0.5, 1.5) - uvAt(0.5, 0.5);
        const glm::dvec2 width = glm::max(
            (glm::abs(duvdx) + glm::abs(duvdy)) * double(c.uvScale * kTexels), glm::dvec2(1.0));
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const glm::dvec2 uv = uvAt(x + 0.5, y + 0.5);
                const glm::dvec2 centre = uv * double(c.uvScale * kTexels);
                const glm::dvec3 linear =
                    ref::boxAverage(texels, centre - 0.5 * width, centre + 0.5 * width);
                uint8_t* out = reference.data<uint8_t>() + (size_t(y) * kSize + x) * 4;
                for (int k = 0; k < 3; ++k)
                    out[k] = uint8_t(std::lround(
                        std::clamp(linearToSrgb(float(linear[k])), 0.0f, 1.0f) * 255.0f));
                out[3] = 255;
                const double edge = std::min({uv.x, 1 - uv.x, uv.y, 1 - uv.y});
                mask.data<uint8_t>()[y * kSize + x] = edge > 1.5 * std::abs(duvdx.x) ? 255 : 0;
            }
        // float32 SAT minus the mean and the GPU's float footprint: measured max 1/255 (see the
        // printed line); a clamped (not split) wrap or an sRGB-byte SAT misses by far more.
        checkImage(std::string("filter_sat_") + c.name, gpu, reference,
                   Tolerance{1.5 / 255.0, 0.0, 0.75 / 255.0}, &mask);

        // The alternative the table avoids: a SAT of the stored sRGB bytes averages encoded values.
        ImageData bytesAsLinear = texture;
        bytesAsLinear.colorSpace = ColorSpace::Linear;
        const ref::PeriodicTexels encoded = ref::texelsOfImage(bytesAsLinear);
        ImageData encodedMean = reference;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const glm::dvec2 centre = uvAt(x + 0.5, y + 0.5) * double(c.uvScale * kTexels);
                const glm::dvec3 v =
                    ref::boxAverage(encoded, centre - 0.5 * width, centre + 0.5 * width);
                for (int k = 0; k < 3; ++k)
                    encodedMean.data<uint8_t>()[(size_t(y) * kSize + x) * 4 + k] =
                        uint8_t(std::lround(v[k] * 255.0));
            }
        const ImageDiff wrong = compareImages(encodedMean, reference, 1.5 / 255.0, &mask);
        std::printf("[ measured ] %s: a SAT of sRGB bytes instead of linear values would give RMSE "
                    "%.4f (%.1f/255)\n",
                    c.name, wrong.rmse, wrong.rmse * 255.0);
    }
}

} // namespace
} // namespace texel::test
