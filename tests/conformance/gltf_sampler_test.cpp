// glTF sampler wrap modes on lavapipe (validation on): the wrap square (gltf_wrap_square.h: uv
// from -1 to 2 on both axes) textured with a 2x2 image (red, green / blue, yellow) through a
// NEAREST sampler with (wrapS, wrapT) = (MIRRORED_REPEAT, CLAMP_TO_EDGE), (CLAMP_TO_EDGE, REPEAT),
// (REPEAT, MIRRORED_REPEAT). Unlit (ambient 1, no light), so each pixel is exactly one texel's
// colour; the reference casts each pixel's ray to the quad's plane and wraps the uv there as
// the Vulkan spec defines the three modes (with u and v different, the sampler's two axes are
// seen to be set separately).
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/gltf_wrap_square.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>

namespace texel::test {
namespace {

const glm::u8vec3 kTexels[2][2] = {{{255, 0, 0}, {0, 255, 0}}, {{0, 0, 255}, {255, 255, 0}}};

class GltfSamplers : public GpuTest {};

TEST_F(GltfSamplers, WrapModesPutTheTexelsTheVulkanRulesSay) {
    const char* names[] = {"repeat", "mirror", "clamp"};
    auto nameOf = [&](int m) { return names[m == kRepeat ? 0 : m == kMirror ? 1 : 2]; };
    QuadImage image{2, 2, {}, 0};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            image.texels.push_back(glm::u8vec4(kTexels[y][x], 255));
    const QuadSpec quad =
        wrapSquare(R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})");
    for (auto [s, t] :
         {std::pair{kMirror, kClamp}, std::pair{kClamp, kRepeat}, std::pair{kRepeat, kMirror}}) {
        const std::string name = std::string("gltf_wrap_") + nameOf(s) + "_" + nameOf(t);
        SCOPED_TRACE(name);
        image.wrapS = s;
        image.wrapT = t;
        const Scene scene = loadSceneText(
            wrapSquareScene(writeQuads(name, {quad}, {image}), "ambient = 1.0\nspecular = 0.0\n"),
            name, testOutputDir());
        ASSERT_EQ(scene.meshes.at(0).material.filter, "nearest");
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        int checked = 0, wrong = 0;
        forEachWrappedTexel(scene.camera, s, t, 0.06, [&](uint32_t x, uint32_t y, int ix, int iy) {
            const uint8_t* px = gpu.data<uint8_t>() + (size_t(y) * kWrapSquareSize + x) * 4;
            ++checked;
            wrong += glm::u8vec3(px[0], px[1], px[2]) != kTexels[iy][ix];
        });
        std::printf("[ measured ] %s: %d of %d pixels off the texel the wrap modes give\n",
                    name.c_str(), wrong, checked);
        EXPECT_GT(checked, 2000);
        EXPECT_EQ(wrong, 0);
    }
}

} // namespace
} // namespace texel::test
