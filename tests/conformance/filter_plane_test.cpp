// The lecture's filter comparison on the built-in `filter-plane` scene (two planes receding to
// the horizon: the checker function texture and a baked 256^2 uv-grid image): every
// material.filter against the CPU exact-footprint reference (the pixel's four corners mapped
// into texture space, texels averaged over the quadrilateral by exact clipping), RMSE per plane,
// as the scene is and with the textures turned 45 degrees (SAT's weak case), and the temporal
// shimmer of each filter under a slowly moving camera.
#include "engine/reference/compare.h"
#include "engine/render/builtin_textures.h"
#include "engine/render/color_texture_storage.h"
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

// Where a plane's texture is minified, per plane: footprints of at least this many texels (the
// checker's "texels" are its cells; a quarter cell is half a cell across, where it aliases).
constexpr double kMinifiedTexels[2] = {0.25, 1.0};

// The scene at kWidth x kHeight. uvRotate: material.uv_rotate in degrees (0: the scene as it is);
// image: the built-in pattern baked into the right plane's 256^2 image (the scene's: uv-grid).
Scene filterPlane(const std::string& filter, int uvRotate = 0,
                  const std::string& image = "uv-grid") {
    return loadScene("filter-plane",
                     {"output.width=" + std::to_string(kWidth),
                      "output.height=" + std::to_string(kHeight), "material.filter=" + filter,
                      "material.uv_rotate=" + std::to_string(uvRotate),
                      "mesh.1.material.texture=baked:" + image});
}

std::vector<ref::PeriodicTexels> planeTexels(const std::string& image = "uv-grid") {
    // Mesh 0: the checker function (2 x 2 cells, 8 per uv); mesh 1: the baked image.
    return {ref::checkerTexels(), ref::texelsOfImage(makeBuiltinTexture(image, 256))};
}

const char* kPlaneNames[2] = {"checker (function)", "uv-grid (image)"};

// RMSE of each filter (kFilters) per plane (kPlaneNames).
using RmseTable = std::map<std::string, std::array<double, 2>>;
struct RmseTables {
    RmseTable all;      // every compared pixel
    RmseTable minified; // only those with a footprint of at least kMinifiedTexels
};

class FilterPlane : public GpuTest {
  protected:
    // Every filter rendered on the GPU against the CPU exact-footprint reference, RMSE of the
    // 8-bit display per plane over the reference's masks (whole footprint on the plane, at most
    // kMaxTexels texels), and over their minified part; printed as a table. Turning the texture
    // leaves the masks unchanged (same corners on the planes, same footprint areas), so every
    // uvRotate compares the same pixels.
    RmseTables rmseAgainstExactFootprint(int uvRotate, const std::string& image = "uv-grid") {
        const Scene base = filterPlane("trilinear", uvRotate, image);
        EXPECT_EQ(base.meshes.size(), 2u);
        const FootprintReference reference =
            exactFootprintImage(base, base.camera, planeTexels(image), kMaxTexels);
        std::vector<ImageData> minifiedMasks = reference.masks;
        for (int p = 0; p < 2; ++p)
            for (size_t i = 0; i < reference.texels.size(); ++i)
                if (reference.texels[i] < kMinifiedTexels[p])
                    minifiedMasks[p].data<uint8_t>()[i] = 0;
        RmseTables rmse;
        for (const std::string& filter : kFilters) {
            FrameRenderer renderer(ctx(), allocator(), filterPlane(filter, uvRotate, image));
            const ImageData gpu = renderer.render().display;
            for (int p = 0; p < 2; ++p) {
                rmse.all[filter][p] =
                    compareImages(gpu, reference.display, 1.0, &reference.masks[p]).rmse;
                rmse.minified[filter][p] =
                    compareImages(gpu, reference.display, 1.0, &minifiedMasks[p]).rmse;
            }
        }
        std::printf("[ measured ] filter-plane %ux%u, uv_rotate %d, image baked:%s, RMSE of the "
                    "display (sRGB, 0..1) vs the exact footprint reference, all compared pixels "
                    "/ minified ones:\n",
                    kWidth, kHeight, uvRotate, image.c_str());
        std::printf("[ measured ] %-12s %24s %24s\n", "filter", "checker (function)",
                    (image + " (image)").c_str());
        for (const std::string& f : kFilters)
            std::printf("[ measured ] %-12s %15.4f / %6.4f %15.4f / %6.4f\n", f.c_str(),
                        rmse.all[f][0], rmse.minified[f][0], rmse.all[f][1], rmse.minified[f][1]);
        return rmse;
    }
};

TEST_F(FilterPlane, RmseAgainstExactFootprintIsOrdered) {
    RmseTable rmse = rmseAgainstExactFootprint(0).all;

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

// SAT's weak case (Crow 1984 averages over the axis-aligned bounding rectangle): the same view
// with both textures turned 45 degrees on their planes (material.uv_rotate), so the long,
// receding footprints lie along the texture's diagonal and their bounding box is far larger than
// they are. The sampler's anisotropic probes (along the footprint's major axis) hardly care.
TEST_F(FilterPlane, RotatedFootprintsHurtSat) {
    const RmseTables aligned = rmseAgainstExactFootprint(0),
                     rotated = rmseAgainstExactFootprint(45);
    const RmseTables alignedChecker = rmseAgainstExactFootprint(0, "checker"),
                     rotatedChecker = rmseAgainstExactFootprint(45, "checker");
    std::printf("[ measured ] aligned -> 45 degrees (all / minified pixels):\n");
    std::printf("[ measured ] %-12s %34s %34s %34s\n", "filter", "checker (function)",
                "uv-grid (image)", "checker (image)");
    auto cell = [](const RmseTables& a, const RmseTables& b, const std::string& f, int p) {
        char text[64];
        std::snprintf(text, sizeof text, "%.4f -> %.4f / %.4f -> %.4f", a.all.at(f)[p],
                      b.all.at(f)[p], a.minified.at(f)[p], b.minified.at(f)[p]);
        return std::string(text);
    };
    for (const std::string& f : kFilters)
        std::printf("[ measured ] %-12s %34s %34s %34s\n", f.c_str(),
                    cell(aligned, rotated, f, 0).c_str(), cell(aligned, rotated, f, 1).c_str(),
                    cell(alignedChecker, rotatedChecker, f, 1).c_str());

    // What the measurement shows (BENCHMARKS.md, "Rotated footprints"), asserted with margins.
    // The images (the SAT path): sat loses 1.24x (uv-grid) and 1.69x (checker image), the
    // sampler's anisotropic filter barely moves (1.08x, 0.98x), so SAT's lead shrinks -- on the
    // high-contrast checker image to 7 %. On the smooth uv-grid SAT stays well ahead: it loses
    // where footprints cover 1-64 texels; the longer diagonal ones already span several of the
    // grid's 32-texel cells, so the exact average is itself near the texture's mean.
    const struct {
        const char* name;
        const RmseTables &a, &r;
        double satLoss; // measured rotated / aligned: 1.24, 1.69
    } images[] = {{"uv-grid (image)", aligned, rotated, 1.15},
                  {"checker (image)", alignedChecker, rotatedChecker, 1.45}};
    for (const auto& im : images) {
        SCOPED_TRACE(im.name);
        const double sat = im.r.all.at("sat")[1] / im.a.all.at("sat")[1];
        const double aniso = im.r.all.at("anisotropic")[1] / im.a.all.at("anisotropic")[1];
        EXPECT_GT(sat, im.satLoss);
        EXPECT_LT(aniso, 1.15);
        EXPECT_GT(sat, 1.08 * aniso);
    }
    EXPECT_LT(rotated.all.at("sat")[1], 0.8 * rotated.all.at("anisotropic")[1]);
    // The checker function: "sat" is the analytic box over the same bounding box. Where it is
    // minified its error grows 2.3x, the split boxes' 1.4x (each piece's box is too large as
    // well, but only by the piece's width).
    const double box = rotated.minified.at("sat")[0] / aligned.minified.at("sat")[0];
    const double split =
        rotated.minified.at("anisotropic")[0] / aligned.minified.at("anisotropic")[0];
    EXPECT_GT(box, 1.8);
    EXPECT_GT(box, 1.3 * split);
    // The GPU reference stays the closest, and is closer than unrotated (0.0071 -> 0.0032 on
    // the checker function, 0.0058 -> 0.0016 on uv-grid: its n x n samples no longer line up
    // with the texel edges); it also checks the GPU's uv_rotate against the CPU reference's (a
    // wrong sign or order would mirror the pattern).
    const std::pair<const RmseTables*, const RmseTables*> pairs[] = {
        {&aligned, &rotated}, {&alignedChecker, &rotatedChecker}};
    for (const auto& [a, r] : pairs)
        for (int p = 0; p < 2; ++p) {
            SCOPED_TRACE(p);
            for (const std::string& f : kFilters) {
                if (f != "reference") {
                    EXPECT_LT(r->all.at("reference")[p], r->all.at(f)[p]) << f;
                }
            }
            EXPECT_LT(r->all.at("reference")[p], 0.75 * a->all.at("reference")[p]);
            EXPECT_LT(r->all.at("reference")[p], 0.006);
        }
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
    std::vector<uint8_t> region[2];
    for (int p = 0; p < 2; ++p) {
        region[p].assign(size_t(kWidth) * kHeight, 1);
        for (const FootprintReference& r : exact)
            for (size_t i = 0; i < region[p].size(); ++i)
                if (r.masks[p].data<uint8_t>()[i] == 0 || r.texels[i] < kMinifiedTexels[p])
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

// How filter = anisotropic stores its image (engine/render/color_texture_storage.h): texel
// decodes the sRGB file on the CPU into linear RGBA16F (llvmpipe's elliptical anisotropic
// filter reads 16-25 texels a pixel, and an sRGB8 texel costs a decode each: BENCHMARKS.md,
// "The quad's anisotropy"). The same filter from 8-bit sRGB is what texel did before. Both
// against the CPU exact footprint on the image plane: RGBA16F must be at least as close
// (its decode is exact and its mip levels are not re-quantized to 8 bits), and the two
// pictures must agree within 2/255 everywhere (the 8-bit levels' rounding and the sampler's
// sRGB decode are all that differ), RMSE within 0.5/255.
TEST_F(FilterPlane, AnisotropicFromHalfFloatsIsAsCloseAsFromSrgb8) {
    const Scene scene = filterPlane("anisotropic");
    const FootprintReference reference =
        exactFootprintImage(scene, scene.camera, planeTexels(), kMaxTexels);
    ImageData halfFloat, srgb8;
    {
        FrameRenderer renderer(ctx(), allocator(), scene); // texel's choice: RGBA16F
        halfFloat = renderer.render().display;
    }
    {
        FrameRendererOptions options;
        options.colorTextureStorage = ColorTextureStorage::Srgb8;
        FrameRenderer renderer(ctx(), allocator(), scene, kDisplayFormat, options);
        srgb8 = renderer.render().display;
    }
    const ImageDiff f16 = compareImages(halfFloat, reference.display, 1.0, &reference.masks[1]);
    const ImageDiff s8 = compareImages(srgb8, reference.display, 1.0, &reference.masks[1]);
    const ImageDiff between = compareImages(halfFloat, srgb8, 1.0, &reference.masks[1]);
    std::printf("[ measured ] anisotropic on the image plane vs the exact footprint: RGBA16F "
                "RMSE %.5f (max %.4f), sRGB8 RMSE %.5f (max %.4f); RGBA16F vs sRGB8: max %.1f/255, "
                "RMSE %.2f/255\n",
                f16.rmse, f16.maxAbs, s8.rmse, s8.maxAbs, between.maxAbs * 255.0,
                between.rmse * 255.0);
    EXPECT_LE(f16.rmse, s8.rmse * 1.001);
    // The renderer's option took effect (FrameRendererOptions::colorTextureStorage): the two
    // storages' pictures are not the same picture.
    EXPECT_GT(between.rmse, 0.0);
    EXPECT_LE(between.maxAbs, 2.0 / 255.0 + 1e-6);
    EXPECT_LE(between.rmse, 0.5 / 255.0);
}

} // namespace
} // namespace texel::test
