// The background's level-0 choice (passes/envmap/background_level.h): the sampled estimate of
// texels per pixel against the largest ratio at every pixel of the view, by the one-pixel
// differences of the face coordinate a rasterizer takes (each pixel's face, extended to its
// neighbours as the face's triangles' interpolants are), for random cameras, rotations and
// face sizes. Whenever the estimate says "magnified everywhere", no pixel may have a level of
// detail above 0; and the estimate must not overstate by much (else the cheap path is lost).
#include "engine/render/view_camera.h"
#include "passes/envmap/background_level.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace texel {
namespace {

struct Exact {
    glm::mat4 viewProj;
    VkExtent2D extent;
    uint32_t faceSize;
    glm::vec2 rotation;

    // The direction through pixel position (px, py) (not necessarily a centre), cube space.
    glm::vec3 cubeDirection(float px, float py) const {
        const glm::mat4 inv = glm::inverse(viewProj);
        const float x = px / float(extent.width) * 2 - 1, y = py / float(extent.height) * 2 - 1;
        const glm::vec4 nearP = inv * glm::vec4(x, y, 0, 1), farP = inv * glm::vec4(x, y, 1, 1);
        const glm::vec3 d = glm::vec3(farP) / farP.w - glm::vec3(nearP) / nearP.w;
        const float c = rotation.x, s = rotation.y;
        const glm::vec3 e(c * d.x - s * d.z, d.y, s * d.x + c * d.z); // envRotate
        return {e.x, e.y, -e.z};                                      // envCubeVector
    }
    // Texel coordinates of direction c on the face of major axis k.
    glm::vec2 texel(glm::vec3 c, int k) const {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        return 0.5f * float(faceSize) * glm::vec2(c[i] / c[k], c[j] / c[k]);
    }
    float largest() const {
        float most = 0;
        for (uint32_t py = 0; py < extent.height; ++py)
            for (uint32_t px = 0; px < extent.width; ++px) {
                const glm::vec3 c = cubeDirection(px + 0.5f, py + 0.5f);
                const glm::vec3 m = glm::abs(c);
                const int k = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
                const glm::vec2 t = texel(c, k);
                const glm::vec2 dx = texel(cubeDirection(px + 1.5f, py + 0.5f), k) - t;
                const glm::vec2 dy = texel(cubeDirection(px + 0.5f, py + 1.5f), k) - t;
                most = std::max(most, std::max(glm::length(dx), glm::length(dy)));
            }
        return most;
    }
};

TEST(BackgroundLevel, MagnifiedOnlyWhereEveryPixelIs) {
    std::mt19937 rng(19);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    int magnified = 0, cases = 0;
    float worstOver = 0; // the largest exact / estimate
    for (int n = 0; n < 120; ++n) {
        Camera c;
        c.position = glm::vec3(unit(rng), unit(rng), unit(rng)) * 5.0f;
        c.target = c.position + glm::vec3(unit(rng), 0.8f * unit(rng), unit(rng));
        c.fov = 10.0f + 100.0f * (0.5f + 0.5f * unit(rng));
        const VkExtent2D extent{uint32_t(24 + 100 * (1 + unit(rng))),
                                uint32_t(24 + 80 * (1 + unit(rng)))};
        const uint32_t faceSize = 4u << uint32_t(3.0f * (1 + unit(rng)));
        const float angle = 3.14159265f * unit(rng);
        const Exact e{ViewCamera::of(c, float(extent.width) / float(extent.height)).viewProj(),
                      extent, faceSize, glm::vec2(std::cos(angle), std::sin(angle))};
        const float estimate =
            backgroundTexelsPerPixel(e.viewProj, e.extent, e.faceSize, e.rotation);
        const float exact = e.largest();
        ++cases;
        worstOver = std::max(worstOver, exact / estimate);
        if (backgroundMagnified(e.viewProj, e.extent, e.faceSize, e.rotation)) {
            ++magnified;
            EXPECT_LE(exact, 1.0f) << "fov " << c.fov << ", " << extent.width << "x"
                                   << extent.height << ", faces " << faceSize;
        }
        // These small views are sampled at every pixel or every second one: the estimate is the
        // exact figure up to the sampling and the difference between a derivative and a
        // one-pixel difference (largest at the short focal lengths of tiny views), which the
        // bound's margin covers.
        EXPECT_LE(exact, estimate / kBackgroundMagnifiedBound);
        EXPECT_GE(exact, 0.8f * estimate);
    }
    std::printf("[ measured ] %d of %d random views magnified everywhere; exact / estimate at "
                "most %.4f\n",
                magnified, cases, worstOver);
    EXPECT_GT(magnified, 10);
    EXPECT_LT(magnified, cases - 10);
}

// Views larger than the sampling grid (every step-th pixel): the estimate against every pixel.
TEST(BackgroundLevel, SampledEstimateOfLargeViewsHoldsTheMargin) {
    std::mt19937 rng(24);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    float worstOver = 0;
    for (int n = 0; n < 6; ++n) {
        Camera c;
        c.position = glm::vec3(0);
        c.target = glm::vec3(unit(rng), 0.8f * unit(rng), unit(rng));
        c.fov = 30.0f + 60.0f * (0.5f + 0.5f * unit(rng));
        const VkExtent2D extent{640, 360};
        const Exact e{ViewCamera::of(c, 640.0f / 360.0f).viewProj(), extent, 256, {1, 0}};
        const float estimate =
            backgroundTexelsPerPixel(e.viewProj, e.extent, e.faceSize, e.rotation);
        worstOver = std::max(worstOver, e.largest() / estimate);
    }
    std::printf("[ measured ] 640x360 views sampled every 8th pixel: exact / estimate at most "
                "%.4f (the bound leaves %.2f)\n",
                worstOver, 1.0f / kBackgroundMagnifiedBound);
    EXPECT_LT(worstOver, 1.0f / kBackgroundMagnifiedBound);
}

// The benchmark's view (texel-bench-envmap: 1280x720, fov 60, 512^2 faces) is magnified
// everywhere; the orientation test's (64x64, fov 90, 64^2 faces) is not.
TEST(BackgroundLevel, BenchmarkViewIsMagnifiedTestViewIsNot) {
    Camera c;
    c.position = glm::vec3(0);
    c.target = glm::vec3(0.3f, 0.1f, -1.0f);
    c.fov = 60;
    const glm::mat4 bench = ViewCamera::of(c, 1280.0f / 720.0f).viewProj();
    const float b = backgroundTexelsPerPixel(bench, {1280, 720}, 512, {1, 0});
    c.target = glm::vec3(0, 0, -1);
    c.fov = 90;
    const float t =
        backgroundTexelsPerPixel(ViewCamera::of(c, 1.0f).viewProj(), {64, 64}, 64, {1, 0});
    std::printf("[ measured ] texels per pixel at most: benchmark view %.3f, test view %.3f\n", b,
                t);
    EXPECT_LE(b, kBackgroundMagnifiedBound);
    EXPECT_GT(t, kBackgroundMagnifiedBound);
}

} // namespace
} // namespace texel
