// glTF sampler wrap modes on a normal texture (the normal technique's map), on lavapipe with
// validation: the wrap square (gltf_wrap_square.h: uv from -1 to 2 on both axes), its
// normalTexture a 2 x 2 map of four tilts (x and y each +-0.5 in tangent space) through a
// sampler of (wrapS, wrapT) = (REPEAT, REPEAT) and (CLAMP_TO_EDGE, MIRRORED_REPEAT). normal_view
// = "normals" shows the world normal as a colour; on this square (tangent +x along u, the map's
// +green up the image = +y) the signs of its x and y say which texel was read. The map is
// sampled trilinearly, so between texel centres it blends, but the sign of each component
// changes exactly where the nearest texel does: the reference is the nearest texel of the
// coordinate wrapped as the Vulkan spec defines each mode, away from the changes.
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/gltf_wrap_square.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>

namespace texel::test {
namespace {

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
        const QuadSpec quad = wrapSquare(R"({"normalTexture":{"index":0},"doubleSided":true})");
        const Scene scene =
            loadSceneText(wrapSquareScene(writeQuads(k.name, {quad}, {map}),
                                          "technique = \"normal\"\nnormal_view = \"normals\"\n"),
                          k.name, testOutputDir());
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        int checked = 0, wrong = 0;
        forEachWrappedTexel(
            scene.camera, k.wrapS, k.wrapT, 0.08, [&](uint32_t x, uint32_t y, int ix, int iy) {
                // n * 0.5 + 0.5 encoded as sRGB: 0.5 linear is 188.
                const uint8_t* px = gpu.data<uint8_t>() + (size_t(y) * kWrapSquareSize + x) * 4;
                const bool xPositive = px[0] > 188, yPositive = px[1] > 188;
                ++checked;
                wrong += xPositive != (ix == 0) || yPositive != (iy == 0);
            });
        std::printf("[ measured ] %s: %d of %d pixels off the texel the wrap modes give\n", k.name,
                    wrong, checked);
        EXPECT_GT(checked, 1500);
        EXPECT_EQ(wrong, 0);
    }
}

} // namespace
} // namespace texel::test
