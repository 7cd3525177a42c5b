// The background where the view magnifies the cube's faces everywhere: the pass then reads
// level 0 alone (passes/envmap/background_level.h), which must be the bilinear lookup of the
// faces' level 0 at each pixel's ray. Six 8x8 faces of random linear colours (EXR), views of
// 96x96 at fov 40 (~0.1 texel a pixel: the level-0 path, asserted), against a CPU model of the
// documented convention (envmap_reference.h's facePoint) sampling the face bilinearly with
// clamp to its edge. Pixels whose neighbours a pixel away land on another face are skipped (the
// GPU's face there is the rasterizer's, the model's the major axis: either clamps to its own
// edge).
#include "engine/io/save_image.h"
#include "engine/render/pipeline_count.h"
#include "engine/render/view_camera.h"
#include "engine/scene/scene_loader.h"
#include "passes/envmap/background_level.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace texel::test {
namespace {

constexpr uint32_t kFace = 8, kSize = 96;

class EnvmapBackground : public GpuTest {};

TEST_F(EnvmapBackground, MagnifiedFacesAreBilinearLevelZero) {
    const std::filesystem::path dir = testOutputDir() / "envmap_background";
    std::filesystem::create_directories(dir);
    const CubeFace order[6] = {CubeFace::PosX, CubeFace::NegX, CubeFace::PosY,
                               CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ};
    const char* names[6] = {"posx", "negx", "posy", "negy", "posz", "negz"};
    std::mt19937 rng(19);
    std::uniform_real_distribution<float> unit(0.05f, 1.0f);
    ImageData faces[6];
    for (int f = 0; f < 6; ++f) {
        faces[int(order[f])] = ImageData::make(kFace, kFace, 4, PixelType::F32, ColorSpace::Linear);
        float* p = faces[int(order[f])].data<float>();
        for (uint32_t i = 0; i < kFace * kFace; ++i)
            p[4 * i] = unit(rng), p[4 * i + 1] = unit(rng), p[4 * i + 2] = unit(rng),
                  p[4 * i + 3] = 1;
        saveImage(dir / ("sky_" + std::string(names[f]) + ".exr"), faces[int(order[f])]);
    }
    // The model: face f's picture at (a, b) in [-1, 1]^2, bilinear, clamped to the face.
    auto model = [&](glm::vec3 d) {
        const FacePoint p = facePoint(d);
        const ImageData& img = faces[int(p.face)];
        const float u = (p.a + 1) * 0.5f * kFace - 0.5f, v = (p.b + 1) * 0.5f * kFace - 0.5f;
        const float x0 = std::floor(u), y0 = std::floor(v), fx = u - x0, fy = v - y0;
        auto texel = [&](float x, float y) {
            const uint32_t xi = uint32_t(std::clamp(x, 0.0f, float(kFace - 1))),
                           yi = uint32_t(std::clamp(y, 0.0f, float(kFace - 1)));
            const float* q = img.data<float>() + (size_t(yi) * kFace + xi) * 4;
            return glm::vec3(q[0], q[1], q[2]);
        };
        return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx),
                        glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
    };

    Scene scene = loadSceneText("[environment]\nfaces_from = \"" + (dir / "sky_").string() +
                                    "\"\n[output]\nwidth = 96\nheight = 96\n",
                                "envmap_background", dir);
    FrameRenderer renderer(ctx(), allocator(), scene);
    // Towards a face's centre, along a face's edge, and at a corner where three faces meet.
    const glm::vec3 targets[3] = {{0.1f, 0.05f, -1}, {1, 0.1f, -1}, {1, 1, -1}};
    for (const glm::vec3& t : targets) {
        Camera c;
        c.position = glm::vec3(0);
        c.target = t;
        c.fov = 40;
        renderer.setCamera(c);
        EXPECT_TRUE(
            backgroundMagnified(ViewCamera::of(c, 1.0f).viewProj(), {kSize, kSize}, kFace, {1, 0}));
        RenderRequest request;
        request.readHdr = true;
        const ImageData hdr = renderer.render(request).hdr;
        double sum = 0, worst = 0;
        uint32_t n = 0;
        for (uint32_t y = 1; y + 1 < kSize; ++y)
            for (uint32_t x = 1; x + 1 < kSize; ++x) {
                const CubeFace face = facePoint(pixelRay(c, kSize, kSize, x, y).direction).face;
                bool edge = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        edge =
                            edge ||
                            facePoint(pixelRay(c, kSize, kSize, x + dx, y + dy).direction).face !=
                                face;
                if (edge) continue;
                const glm::vec3 want = model(pixelRay(c, kSize, kSize, x, y).direction);
                const glm::dvec4 got = hdrTexel(hdr, x, y);
                for (int k = 0; k < 3; ++k) {
                    const double e = std::abs(got[k] - want[k]);
                    sum += e * e;
                    worst = std::max(worst, e);
                }
                ++n;
            }
        const double rmse = std::sqrt(sum / (3.0 * n));
        std::printf("[ measured ] background towards (%g, %g, %g), level 0 alone: %u pixels, "
                    "RMSE %.5f, max %.5f (tolerance: RMSE 1e-3, max 4e-3: RGBA16F cube and "
                    "target)\n",
                    t.x, t.y, t.z, n, rmse, worst);
        EXPECT_GT(n, 6000u);
        EXPECT_LT(rmse, 1e-3);
        EXPECT_LT(worst, 4e-3);
    }
}

// FrameRendererOptions::background (measurement only: texel-bench-envmap's ablation) is a
// renderer's own choice: asked for, the rays' pipeline is made beside the faces'
// (BackgroundPass::prepare), and where the view magnifies every face the rays' frame shows the
// faces' frame (the same texels and weights; only pixels on a face edge may take the other
// face's clamped texel). A lat-long of 64x32 (16^2 faces), 96x96 at fov 40.
TEST_F(EnvmapBackground, RaysAreARendererOptionAndDrawTheFacesFrame) {
    const std::filesystem::path file = testOutputDir() / "envmap_background_rays.exr";
    ImageData img = ImageData::make(64, 32, 4, PixelType::F32, ColorSpace::Linear);
    for (uint32_t y = 0; y < 32; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            float* p = img.data<float>() + (size_t(y) * 64 + x) * 4;
            p[0] = 0.5f + 0.4f * std::sin(0.4f * float(x));
            p[1] = 0.5f + 0.4f * std::cos(0.3f * float(y));
            p[2] = float(x + y) / 96.0f;
            p[3] = 1.0f;
        }
    std::filesystem::create_directories(file.parent_path());
    saveImage(file, img);
    Scene scene = loadSceneText("[environment]\nfile = \"" + file.string() +
                                    "\"\n[camera]\nposition = [0.0, 0.0, 0.0]\ntarget = [0.3, 0.2, "
                                    "-1.0]\nfov = 40\n[output]\nwidth = 96\nheight = 96\n",
                                "envmap_background_rays", file.parent_path());
    // The rays are drawn only where the faces are magnified everywhere (else the faces are).
    ASSERT_TRUE(backgroundMagnified(ViewCamera::of(scene.camera, 1.0f).viewProj(), {kSize, kSize},
                                    64 / 4, {1, 0}));
    uint64_t pipelines[2] = {0, 0};
    ImageData frames[2];
    for (const bool rays : {false, true}) {
        FrameRendererOptions options;
        options.background.rays = rays;
        const uint64_t before = pipelinesCreated();
        FrameRenderer renderer(ctx(), allocator(), scene, kDisplayFormat, options);
        pipelines[rays] = pipelinesCreated() - before;
        RenderRequest request;
        request.readHdr = true;
        frames[rays] = renderer.render(request).hdr;
    }
    EXPECT_EQ(pipelines[true], pipelines[false] + 1) << "the rays' pipeline was not made";
    double sum = 0, worst = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::dvec4 a = hdrTexel(frames[0], x, y), b = hdrTexel(frames[1], x, y);
            for (int k = 0; k < 3; ++k) {
                sum += (a[k] - b[k]) * (a[k] - b[k]);
                worst = std::max(worst, std::abs(a[k] - b[k]));
            }
        }
    const double rmse = std::sqrt(sum / (3.0 * kSize * kSize));
    // Measured RMSE 1e-5, max 4.9e-4 (one RGBA16F step below 1, on face edges).
    std::printf("[ measured ] background by rays vs by faces, 96x96: RMSE %.5f, max %.5f "
                "(tolerance: RMSE 1e-4, max 2e-3)\n",
                rmse, worst);
    EXPECT_LT(rmse, 1e-4);
    EXPECT_LT(worst, 2e-3);
}

} // namespace
} // namespace texel::test
