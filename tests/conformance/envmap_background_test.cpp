// The background where the view magnifies the cube's faces everywhere: the pass then reads
// level 0 alone (passes/envmap/background_level.h), which must be the bilinear lookup of the
// faces' level 0 at each pixel's ray. Six 8x8 faces of random linear colours (EXR), views of
// 96x96 at fov 40 (~0.1 texel a pixel: the level-0 path, asserted), against a CPU model of the
// documented convention (envmap_reference.h's facePoint) sampling the face bilinearly with
// clamp to its edge. Pixels whose neighbours a pixel away land on another face are skipped (the
// GPU's face there is the rasterizer's, the model's the major axis: either clamps to its own
// edge).
#include "engine/io/save_image.h"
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

} // namespace
} // namespace texel::test
