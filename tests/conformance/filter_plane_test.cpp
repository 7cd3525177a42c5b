// The lecture's filter comparison on the built-in `filter-plane` scene (two planes receding to
// the horizon: the checker function texture and a baked 256^2 uv-grid image): every
// material.filter against the CPU exact-footprint reference (the pixel's four corners mapped
// into texture space, texels averaged over the quadrilateral by exact clipping), RMSE per plane,
// and the temporal shimmer of each filter under a slowly moving camera.
#include "engine/reference/compare.h"
#include "engine/render/builtin_textures.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/filter_reference.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace texel::test {
namespace {

constexpr uint32_t kWidth = 256, kHeight = 128;
// Footprints above this many texels are left out of the comparison (only the last rows before
// the plane's far edge; they bound the CPU reference's time).
constexpr double kMaxTexels = 20000;
const std::vector<std::string> kFilters{"nearest",     "bilinear", "trilinear",
                                        "anisotropic", "sat",      "reference"};

Scene filterPlane(const std::string& filter) {
    return loadScene("filter-plane",
                     {"output.width=" + std::to_string(kWidth),
                      "output.height=" + std::to_string(kHeight), "material.filter=" + filter});
}

std::vector<ref::PeriodicTexels> planeTexels() {
    // Mesh 0: the checker function (2 x 2 cells, 8 per uv); mesh 1: the baked uv-grid image.
    return {ref::checkerTexels(), ref::texelsOfImage(makeBuiltinTexture("uv-grid", 256))};
}

const char* kPlaneNames[2] = {"checker (function)", "uv-grid (image)"};

class FilterPlane : public GpuTest {};

TEST_F(FilterPlane, RmseAgainstExactFootprintIsOrdered) {
    const Scene base = filterPlane("trilinear");
    ASSERT_EQ(base.meshes.size(), 2u);
    const FootprintReference reference =
        exactFootprintImage(base, base.camera, planeTexels(), kMaxTexels);

    std::map<std::string, std::array<double, 2>> rmse;
    for (const std::string& filter : kFilters) {
        FrameRenderer renderer(ctx(), allocator(), filterPlane(filter));
        const ImageData gpu = renderer.render().display;
        for (int p = 0; p < 2; ++p)
            rmse[filter][p] = compareImages(gpu, reference.display, 1.0, &reference.masks[p]).rmse;
    }
    std::printf("[ measured ] filter-plane %ux%u, RMSE of the display (sRGB, 0..1) vs the exact "
                "footprint reference:\n",
                kWidth, kHeight);
    std::printf("[ measured ] %-12s %20s %20s\n", "filter", kPlaneNames[0], kPlaneNames[1]);
    for (const std::string& f : kFilters)
        std::printf("[ measured ] %-12s %20.4f %20.4f\n", f.c_str(), rmse[f][0], rmse[f][1]);

    // What the measurement shows (BENCHMARKS.md, "Filter quality"), asserted with margins:
    for (int p = 0; p < 2; ++p) {
        SCOPED_TRACE(kPlaneNames[p]);
        // Nearest is the worst. Bilinear has no mipmaps either: no better under minification
        // (for the function texture both are the same point sample).
        EXPECT_LE(rmse["bilinear"][p], rmse["nearest"][p]);
        // Trilinear helps, but only ~1.5x on the image: it picks the level of the footprint's long
        // (receding) axis and blurs across it too. SAT and anisotropic are several times better.
        EXPECT_LT(rmse["trilinear"][p], 0.75 * rmse["nearest"][p]);
        for (const char* f : {"anisotropic", "sat"})
            EXPECT_LT(rmse[f][p], 0.35 * rmse["nearest"][p]) << f;
        EXPECT_LT(rmse["anisotropic"][p], rmse["trilinear"][p]);
        // The GPU reference mode integrates the same quadrilateral (256+ samples): the closest.
        for (const std::string& f : kFilters) {
            if (f != "reference") {
                EXPECT_LT(rmse["reference"][p], rmse[f][p]) << f;
            }
        }
        EXPECT_LT(rmse["reference"][p], 0.012);
    }
    // Best of the fast filters differs by texture: on the image, SAT -- on this view the
    // footprints are nearly axis-aligned in texture space, so their bounding box is almost the
    // footprint itself; on the checker function, the split boxes of the anisotropic analogue,
    // because its single box (= trilinear = sat for functions) is the bounding box of the
    // derivative parallelogram, which is slanted off-centre and so too long.
    EXPECT_LT(rmse["sat"][1], rmse["anisotropic"][1]);
    EXPECT_LT(rmse["anisotropic"][0], rmse["sat"][0]);
}

// Temporal shimmer: the camera creeps forward (0.02 units a frame: ~1.3 texels of the image and
// 1/12 of a checker cell at the bottom of the view) over 5 frames. Compared where the texture is
// minified (footprint >= 1 texel of the image, >= 1/4 cell of the checker: where aliasing lives):
//   change  mean |F(k+1) - F(k)|: how much the picture moves, true motion plus flicker;
//   shimmer mean |(F(k+1) - F(k)) - (E(k+1) - E(k))|, E the exact filter: the change that the
//           pattern's real motion does not explain -- aliasing crawling and flickering.
TEST_F(FilterPlane, TemporalShimmerPerFilter) {
    constexpr int kFrames = 5;
    constexpr float kStep = 0.02f;
    const Scene base = filterPlane("trilinear");
    auto cameraAt = [&](int frame) {
        Camera c = base.camera;
        c.position.z -= kStep * float(frame);
        c.target.z -= kStep * float(frame);
        return c;
    };
    const std::vector<ref::PeriodicTexels> texels = planeTexels();
    std::vector<FootprintReference> exact;
    for (int f = 0; f < kFrames; ++f)
        exact.push_back(exactFootprintImage(base, cameraAt(f), texels, kMaxTexels));
    const double minTexels[2] = {0.25, 1.0};
    std::vector<uint8_t> region[2];
    for (int p = 0; p < 2; ++p) {
        region[p].assign(size_t(kWidth) * kHeight, 1);
        for (const FootprintReference& r : exact)
            for (size_t i = 0; i < region[p].size(); ++i)
                if (r.masks[p].data<uint8_t>()[i] == 0 || r.texels[i] < minTexels[p])
                    region[p][i] = 0;
    }
    struct Measure {
        double change = 0, shimmer = 0;
    };
    auto measure = [&](const std::vector<ImageData>& frames, int p) {
        Measure m;
        uint64_t n = 0;
        for (size_t f = 1; f < frames.size(); ++f)
            for (size_t i = 0; i < region[p].size(); ++i) {
                if (!region[p][i]) continue;
                for (size_t k = i * 4; k < i * 4 + 3; ++k) {
                    const double d = (int(frames[f].data<uint8_t>()[k]) -
                                      int(frames[f - 1].data<uint8_t>()[k])) /
                                     255.0;
                    const double e = (int(exact[f].display.data<uint8_t>()[k]) -
                                      int(exact[f - 1].display.data<uint8_t>()[k])) /
                                     255.0;
                    m.change += std::abs(d), m.shimmer += std::abs(d - e), ++n;
                }
            }
        m.change /= double(n), m.shimmer /= double(n);
        return m;
    };
    std::vector<ImageData> exactFrames;
    for (const FootprintReference& r : exact)
        exactFrames.push_back(r.display);

    std::map<std::string, std::array<Measure, 2>> result;
    const std::vector<std::string> filters{"nearest", "bilinear", "trilinear", "anisotropic",
                                           "sat"};
    for (const std::string& filter : filters) {
        FrameRenderer renderer(ctx(), allocator(), filterPlane(filter));
        std::vector<ImageData> frames;
        for (int f = 0; f < kFrames; ++f) {
            renderer.setCamera(cameraAt(f));
            frames.push_back(renderer.render().display);
        }
        for (int p = 0; p < 2; ++p)
            result[filter][p] = measure(frames, p);
    }
    std::printf("[ measured ] filter-plane %ux%u, camera +%.2f a frame, %d frames, minified pixels "
                "only (%zu checker, %zu image):\n",
                kWidth, kHeight, kStep, kFrames,
                size_t(std::count(region[0].begin(), region[0].end(), 1)),
                size_t(std::count(region[1].begin(), region[1].end(), 1)));
    std::printf("[ measured ] %-12s %16s %16s %16s %16s\n", "filter", "checker change",
                "checker shimmer", "image change", "image shimmer");
    for (const std::string& f : filters)
        std::printf("[ measured ] %-12s %16.4f %16.4f %16.4f %16.4f\n", f.c_str(),
                    result[f][0].change, result[f][0].shimmer, result[f][1].change,
                    result[f][1].shimmer);
    std::printf("[ measured ] %-12s %16.4f %16s %16.4f %16s\n", "exact (CPU)",
                measure(exactFrames, 0).change, "0", measure(exactFrames, 1).change, "0");

    for (int p = 0; p < 2; ++p) {
        SCOPED_TRACE(kPlaneNames[p]);
        for (const char* f : {"trilinear", "anisotropic", "sat"}) {
            // Prefiltering removes at least half of the flicker of point sampling.
            EXPECT_LT(result[f][p].shimmer, 0.5 * result["nearest"][p].shimmer) << f;
            EXPECT_LT(result[f][p].change, result["nearest"][p].change) << f;
        }
    }
}

} // namespace
} // namespace texel::test
