// glTF sampler wrap modes on a normal texture (the normal technique's map), on lavapipe with
// validation: a square written here whose uv runs from -1 to 2 on both axes, its normalTexture
// a 2 x 2 map of four tilts (x and y each +-0.5 in tangent space) through a sampler of
// (wrapS, wrapT) = (REPEAT, REPEAT) and (CLAMP_TO_EDGE, MIRRORED_REPEAT). normal_view =
// "normals" shows the world normal as a colour; on this square (tangent +x along u, the map's
// +green up the image = +y) the signs of its x and y say which texel was read. The map is
// sampled trilinearly, so between texel centres it blends, but the sign of each component
// changes exactly where the nearest texel does: the reference is the nearest texel of the
// coordinate wrapped as the Vulkan spec defines each mode, away from the changes.
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/gltf_quads.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 96;
constexpr int kRepeat = 10497, kMirror = 33648, kClamp = 33071;

double wrap(int mode, double s) {
    if (mode == kRepeat) return s - std::floor(s);
    if (mode == kClamp) return std::clamp(s, 0.0, 1.0);
    const double m = s - 2.0 * std::floor(s / 2.0);
    return m <= 1.0 ? m : 2.0 - m;
}

class GltfNormalWrap : public GpuTest {};

TEST_F(GltfNormalWrap, NormalTexturesWrapAsTheirSamplerSays) {
    // Texel (ix, iy) tilts by x = +0.5 (ix 0) or -0.5 (ix 1), y = +0.5 (iy 0) or -0.5 (iy 1).
    QuadImage map{2, 2, {}, 0};
    for (int iy = 0; iy < 2; ++iy)
        for (int ix = 0; ix < 2; ++ix)
            map.texels.push_back({uint8_t(ix ? 64 : 191), uint8_t(iy ? 64 : 191), 218, 255});
    const struct {
        const char* name;
        int sampler, wrapS, wrapT;
    } cases[] = {{"gltf_normal_wrap_repeat", 0, kRepeat, kRepeat},
                 {"gltf_normal_wrap_clamp_mirror", 1, kClamp, kMirror}};
    for (const auto& k : cases) {
        SCOPED_TRACE(k.name);
        map.sampler = k.sampler;
        QuadSpec quad{1, 0, glm::vec3(1), R"({"normalTexture":{"index":0},"doubleSided":true})"};
        quad.uv0 = {-1, -1};
        quad.uv1 = {2, 2};
        const Scene scene = loadSceneText(R"([camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
file = ")" + writeQuads(k.name, {quad}, {map}).string() +
                                              R"("
[mesh.material]
technique = "normal"
normal_view = "normals"
[output]
width = 96
height = 96
background = [0.0, 0.0, 0.0]
)",
                                          k.name, testOutputDir());
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        int checked = 0, wrong = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
                const glm::dvec3 p = glm::dvec3(r.origin) -
                                     double(r.origin.z / r.direction.z) * glm::dvec3(r.direction);
                if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;
                const glm::dvec2 uv(-1.0 + 1.5 * (p.x + 1.0), -1.0 + 1.5 * (1.0 - p.y));
                const glm::dvec2 w(wrap(k.wrapS, uv.x), wrap(k.wrapT, uv.y));
                auto nearHalf = [](double c) {
                    return std::abs(c * 2.0 - std::round(c * 2.0)) < 0.12;
                };
                if (nearHalf(uv.x) || nearHalf(uv.y) || std::abs(w.x - 0.5) < 0.08 ||
                    std::abs(w.y - 0.5) < 0.08)
                    continue;
                const int ix = std::min(int(w.x * 2.0), 1), iy = std::min(int(w.y * 2.0), 1);
                // n * 0.5 + 0.5 encoded as sRGB: 0.5 linear is 188.
                const uint8_t* px = gpu.data<uint8_t>() + (size_t(y) * kSize + x) * 4;
                const bool xPositive = px[0] > 188, yPositive = px[1] > 188;
                ++checked;
                wrong += xPositive != (ix == 0) || yPositive != (iy == 0);
            }
        std::printf("[ measured ] %s: %d of %d pixels off the texel the wrap modes give\n", k.name,
                    wrong, checked);
        EXPECT_GT(checked, 1500);
        EXPECT_EQ(wrong, 0);
    }
}

} // namespace
} // namespace texel::test
