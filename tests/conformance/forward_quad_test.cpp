// The forward pass on a textured quad facing the camera, against a CPU reference that
// ray-casts the quad, computes (u, v) from the plane's documented parametrization and samples
// the same texture with an independent bilinear filter (engine/reference).
#include "engine/io/color.h"
#include "engine/io/convert.h"
#include "engine/io/save_image.h"
#include "engine/reference/sampling.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/quad_scene.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"
#include "tests/harness/test_textures.h"

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kQuadSize = 1.0f; // makePlane(2) scaled by 0.5: P = (u - 1/2, 0, v - 1/2)

class ForwardQuad : public GpuTest {};

TEST_F(ForwardQuad, MatchesBilinearReference) {
    const std::filesystem::path texPath = testOutputDir() / "forward_quad_texture.png";
    const ImageData texture = randomTexture(8, 7);
    saveImage(texPath, texture);

    const std::string toml = facingQuadScene(texPath.string(), "filter = \"bilinear\"");
    Scene scene = loadSceneText(toml, "forward_quad", testOutputDir());
    ASSERT_TRUE(scene.lights.empty());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;

    // Reference: ray-plane intersection; rotateX(90) maps the plane to z = 0 with
    // world x = (u - 1/2) * size and world y = -(v - 1/2) * size.
    const ImageData linearTexture = convert(texture, PixelType::F32, ColorSpace::Linear, 4);
    ImageData reference = ImageData::make(kSize, kSize, 4, PixelType::U8, ColorSpace::SRGB);
    ImageData mask = ImageData::make(kSize, kSize, 1, PixelType::U8, ColorSpace::Linear);
    const float pixelInUV = 2.0f * std::tan(glm::radians(22.5f)) * 2.0f / kSize / kQuadSize;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
            const float t = -ray.origin.z / ray.direction.z;
            const glm::vec3 p = ray.origin + t * ray.direction;
            const glm::vec2 uv(p.x / kQuadSize + 0.5f, -p.y / kQuadSize + 0.5f);
            const bool inside = uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1;
            glm::vec4 c =
                inside ? sampleBilinear(linearTexture, uv, Wrap::Repeat) : glm::vec4(0, 0, 0, 1);
            uint8_t* out = reference.data<uint8_t>() + (y * kSize + x) * 4;
            for (int i = 0; i < 3; ++i)
                out[i] = uint8_t(std::lround(std::clamp(linearToSrgb(c[i]), 0.0f, 1.0f) * 255.0f));
            out[3] = 255;
            // Pixels whose centre is within 1.5 pixels of the quad's edge are coverage
            // decisions, not texturing: leave them out.
            const float edge = std::min({uv.x, 1 - uv.x, uv.y, 1 - uv.y});
            mask.data<uint8_t>()[y * kSize + x] = std::abs(edge) > 1.5f * pixelInUV ? 255 : 0;
        }
    // GPUs blend with reduced-precision (typically 8-bit) bilinear weights and round the sRGB
    // encode once more: measured on lavapipe, max 1/255 (RMSE 0.0008). Every pixel must be
    // within 1.5/255 — a mirrored, shifted or nearest-filtered mapping misses by far more.
    checkImage("forward_quad", gpu, reference, Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0}, &mask);
}

} // namespace
} // namespace texel::test
