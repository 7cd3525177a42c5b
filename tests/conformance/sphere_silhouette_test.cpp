// The rasterized sphere's silhouette against the analytic one: a pixel is covered when the
// ray through its centre hits the sphere |p| = r. The mesh is an inscribed polygon
// (64 x 32 segments), at most r(1 - cos(pi/64)) ~ 0.0012 r inside the sphere, so only pixels
// whose centre lies within a small fraction of a pixel of the outline may disagree.
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>

namespace texel::test {
namespace {

class SphereSilhouette : public GpuTest {};

TEST_F(SphereSilhouette, MatchesAnalyticOutline) {
    constexpr uint32_t kSize = 128;
    Scene scene = loadSceneText(R"(
[camera]
position = [0.0, 0.0, 4.0]
target = [0.0, 0.0, 0.0]
fov = 40
[[mesh]]
shape = "sphere"
[mesh.material]
texture = "white"
ambient = 1.0
specular = 0.0
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)",
                                "sphere_silhouette", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;

    uint64_t analytic = 0, rendered = 0, mismatched = 0, farMismatches = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
            // Distance of the ray from the sphere centre (origin), in units of the radius 1.
            const float along = -glm::dot(ray.origin, ray.direction);
            const float dist = glm::length(ray.origin + along * ray.direction);
            const bool inside = dist < 1.0f;
            const bool covered = gpu.data<uint8_t>()[(y * kSize + x) * 4] > 127;
            analytic += inside;
            rendered += covered;
            if (inside != covered) {
                ++mismatched;
                // One pixel at the silhouette spans ~ 2 tan(20deg) * 4 / 128 = 0.0227 units.
                if (std::abs(dist - 1.0f) > 0.0227f) ++farMismatches;
            }
        }
    std::printf("[ measured ] sphere silhouette: %llu analytic pixels, %llu rendered, %llu differ "
                "(%llu more than one pixel from the outline)\n",
                (unsigned long long)analytic, (unsigned long long)rendered,
                (unsigned long long)mismatched, (unsigned long long)farMismatches);
    EXPECT_GT(analytic, 2000u); // the sphere fills a good part of the view
    EXPECT_EQ(farMismatches, 0u);
    EXPECT_LE(double(mismatched), 0.01 * double(analytic));
}

} // namespace
} // namespace texel::test
