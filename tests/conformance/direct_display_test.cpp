// Direct display output (FrameRendererOptions::directDisplay, issue 24): when no pass needs HDR
// radiance, the surface shaders write clamp(radiance * exposure) into the 8-bit sRGB target
// themselves, and the frame has no HDR image and no tonemap pass. The reference is the other
// path, HDR then the tonemap pass (whose own output is tested against CPU references across the
// suite): the two PNGs must agree within 1/255 per channel, for every built-in scene. They differ
// only where the HDR path's half-float rounding of radiance (a relative 2^-11) moves a value
// across an 8-bit rounding boundary. The every-scene test's renderers also serve the clipped
// view's check (view_scissor_check.h) on both paths.
#include "engine/io/color.h"
#include "engine/io/save_image.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/view_scissor_check.h"
#include "tests/harness/gpu_test.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace texel::test {
namespace {

class DirectDisplay : public GpuTest {};

struct Difference {
    int maxChannel = 0;     // the largest difference of one channel, in 1/255
    uint32_t pixels = 0;    // pixels with any difference
};

Difference compare(const ImageData& a, const ImageData& b) {
    Difference d;
    for (size_t i = 0; i < a.bytes.size(); i += 4) {
        bool differs = false;
        for (size_t c = 0; c < 4; ++c) {
            const int delta = std::abs(int(a.bytes[i + c]) - int(b.bytes[i + c]));
            d.maxChannel = std::max(d.maxChannel, delta);
            differs = differs || delta != 0;
        }
        d.pixels += differs;
    }
    return d;
}

struct Frame {
    RenderResult result;
    bool direct = false;
};

std::unique_ptr<FrameRenderer> renderer(Context& ctx, Allocator& allocator, const Scene& scene,
                                        bool direct) {
    FrameRendererOptions options;
    options.directDisplay = direct;
    return std::make_unique<FrameRenderer>(ctx, allocator, scene, kDisplayFormat, options);
}

Frame render(Context& ctx, Allocator& allocator, const Scene& scene, bool direct) {
    const std::unique_ptr<FrameRenderer> r = renderer(ctx, allocator, scene, direct);
    return {r->render(), r->drawsDisplayDirectly()};
}

bool hasTonemapPass(const RenderResult& r) { return r.graphDump.find("tonemap") != std::string::npos; }

// Small frames: the comparison is per pixel, the size does not matter (the clipped view's check
// is made on frames of this size too).
const std::vector<std::string> kSmall = {"output.width=" + std::to_string(kScissorWidth),
                                         "output.height=" + std::to_string(kScissorHeight)};

// Each scene's two renderers (their pipelines are nearly all of this test's time) also draw the
// view clipped to the part beside texel-view's panel: on the direct path where the scene
// qualifies, and on the HDR path always.
TEST_F(DirectDisplay, EveryBuiltInSceneGivesTheTonemappedPngWithin1Of255) {
    int direct = 0;
    for (const std::string& name : builtinSceneNames()) {
        const Scene scene = loadScene(name, kSmall);
        const auto hdrRenderer = renderer(ctx(), allocator(), scene, false);
        const auto displayRenderer = renderer(ctx(), allocator(), scene, true);
        const Frame hdr{hdrRenderer->render(), hdrRenderer->drawsDisplayDirectly()};
        const Frame display{displayRenderer->render(), displayRenderer->drawsDisplayDirectly()};
        ASSERT_FALSE(hdr.direct);
        ASSERT_TRUE(hasTonemapPass(hdr.result)) << name;
        const Difference d = compare(hdr.result.display, display.result.display);
        std::printf("  %-22s %-28s max %d/255, %u of %u pixels differ\n", name.c_str(),
                    display.direct ? "direct" : "HDR (does not qualify)", d.maxChannel, d.pixels,
                    hdr.result.display.width * hdr.result.display.height);
        EXPECT_EQ(hasTonemapPass(display.result), !display.direct) << name;
        EXPECT_LE(d.maxChannel, 1) << name;
        // A scene that does not qualify renders exactly as without the option.
        if (!display.direct) EXPECT_EQ(d.pixels, 0u) << name;
        direct += display.direct;
        // The clipped view: the HDR path, and the direct one where it is another path.
        expectDrawsOnlyTheVisiblePart(*hdrRenderer, name);
        if (display.direct) expectDrawsOnlyTheVisiblePart(*displayRenderer, name);
    }
    // Decals and blended techniques keep HDR (compose has decals); the rest qualify.
    EXPECT_GE(direct, 15);
}

// Where the two differ most often (the background of the mapping scenes and of sphere), the
// direct path is the exact one: its background is the clear colour, encoded by the driver, while
// the HDR path's goes through the tonemap shader's sRGB store, which llvmpipe approximates.
TEST_F(DirectDisplay, TheBackgroundIsTheExactSrgbEncodingOfTheClearColour) {
    const Scene scene = loadScene("sphere", kSmall);
    const Frame hdr = render(ctx(), allocator(), scene, false);
    const Frame display = render(ctx(), allocator(), scene, true);
    ASSERT_TRUE(display.direct);
    const glm::vec3 bg = scene.output.background;
    for (int c = 0; c < 3; ++c) {
        const int exact = int(std::lround(linearToSrgb(bg[c]) * 255.0f));
        std::printf("  background channel %d = %.3f: exact %d, direct %d, HDR + tonemap %d\n", c,
                    bg[c], exact, int(display.result.display.bytes[c]), int(hdr.result.display.bytes[c]));
        EXPECT_EQ(int(display.result.display.bytes[c]), exact);
    }
}

TEST_F(DirectDisplay, ExposureIsAppliedInTheShader) {
    const Scene scene = loadScene("default", {"output.width=96", "output.height=64",
                                              "output.exposure=2.5"});
    const Frame hdr = render(ctx(), allocator(), scene, false);
    const Frame display = render(ctx(), allocator(), scene, true);
    ASSERT_TRUE(display.direct);
    const Difference d = compare(hdr.result.display, display.result.display);
    std::printf("  exposure 2.5: max %d/255, %u pixels differ\n", d.maxChannel, d.pixels);
    EXPECT_LE(d.maxChannel, 1);
}

TEST_F(DirectDisplay, AStageAddedLaterTakesTheFrameBackToHdr) {
    FrameRendererOptions options;
    options.directDisplay = true;
    FrameRenderer renderer(ctx(), allocator(), loadScene("quad", kSmall), kDisplayFormat, options);
    ASSERT_TRUE(renderer.drawsDisplayDirectly());
    const ImageData before = renderer.render().display;
    bool ran = false;
    renderer.addStage(FrameStage::Blended, "test stage",
                      [&](RenderGraph&, FrameResources& view) {
                          ran = true;
                          EXPECT_EQ(view.variant.colorFormat(), kHdrFormat);
                      });
    EXPECT_FALSE(renderer.drawsDisplayDirectly());
    const RenderResult after = renderer.render();
    EXPECT_TRUE(ran);
    EXPECT_TRUE(hasTonemapPass(after));
    EXPECT_LE(compare(before, after.display).maxChannel, 1);
}

TEST_F(DirectDisplay, LiveExposureChangeIsAValue) {
    FrameRendererOptions options;
    options.directDisplay = true;
    FrameRenderer renderer(ctx(), allocator(), loadScene("sphere", kSmall), kDisplayFormat,
                           options);
    ASSERT_TRUE(renderer.drawsDisplayDirectly());
    // The exposure is in the frame's uniforms (FrameUniforms::display): no pipeline changes.
    const ChangeResult change = renderer.set("output.exposure", "0.5");
    EXPECT_EQ(change.pipelinesCreated, 0u);
    EXPECT_EQ(change.plan.kind, ChangeKind::Value);
    const ImageData live = renderer.render().display;
    const Frame reference = render(
        ctx(), allocator(),
        loadScene("sphere", {"output.width=96", "output.height=64", "output.exposure=0.5"}),
        false);
    const Difference d = compare(reference.result.display, live);
    std::printf("  live exposure 0.5: max %d/255, %u pixels differ\n", d.maxChannel, d.pixels);
    EXPECT_LE(d.maxChannel, 1);
}

// An HDR lat-long with structure everywhere and radiance up to 2.2, so the clamp matters.
std::filesystem::path hdrEnvironment() {
    const std::filesystem::path file = testOutputDir() / "direct_display_environment.exr";
    constexpr uint32_t w = 256, h = 128;
    ImageData img = ImageData::make(w, h, 4, PixelType::F32, ColorSpace::Linear);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const float u = (float(x) + 0.5f) / float(w), v = (float(y) + 0.5f) / float(h);
            float* p = img.data<float>() + (size_t(y) * w + x) * 4;
            p[0] = 1.1f + 1.1f * std::sin(19.0f * u) * std::cos(7.0f * v);
            p[1] = 0.6f + 0.5f * std::sin(11.0f * v + 5.0f * u);
            p[2] = 1.6f * (1.0f - v) + 0.05f;
            p[3] = 1.0f;
        }
    std::filesystem::create_directories(file.parent_path());
    saveImage(file, img);
    return file;
}

// The environment background (passes/envmap's BackgroundPass) writes the display format itself
// (frameOutput), so a scene with one keeps direct display: behind nothing, behind forward and
// bump meshes, turned and brightened (the environment's rotation and intensity), at two
// exposures, each within 1/255 of HDR + tonemap.
TEST_F(DirectDisplay, TheEnvironmentBackgroundIsDrawnDirectlyWithin1Of255) {
    const std::string environment = "[environment]\nfile = \"" + hdrEnvironment().string() +
                                    "\"\nbackground = true\nrotation = 30\nintensity = 1.3\n";
    const std::string camera =
        "[camera]\nposition = [0.0, 0.6, 3.0]\ntarget = [0.3, 0.2, 0.0]\nfov = 70\n";
    const std::string meshes = R"(
[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.4]
[[mesh]]
shape = "sphere"
translate = [-0.6, 0.2, 0.0]
scale = [0.6, 0.6, 0.6]
[mesh.material]
texture = "baked:uv-grid"
[[mesh]]
shape = "torus"
translate = [0.9, 0.2, -0.5]
scale = [0.5, 0.5, 0.5]
[mesh.material]
technique = "bump"
height = "sine"
)";
    struct Case {
        const char* label;
        std::string text;
        const char* exposure;
    };
    const Case cases[] = {{"background alone", environment + camera, "1.0"},
                          {"behind forward + bump", environment + camera + meshes, "1.0"},
                          {"behind them, exposure 0.6", environment + camera + meshes, "0.6"}};
    for (const Case& c : cases) {
        const Scene scene =
            loadSceneText(c.text, "direct_display_test", ".",
                          {"output.width=96", "output.height=64",
                           std::string("output.exposure=") + c.exposure});
        const Frame hdr = render(ctx(), allocator(), scene, false);
        const Frame display = render(ctx(), allocator(), scene, true);
        ASSERT_FALSE(hdr.direct);
        ASSERT_TRUE(hasTonemapPass(hdr.result)) << c.label;
        EXPECT_TRUE(display.direct) << c.label;
        EXPECT_FALSE(hasTonemapPass(display.result)) << c.label;
        EXPECT_NE(display.result.graphDump.find("environment background"), std::string::npos)
            << c.label;
        const Difference d = compare(hdr.result.display, display.result.display);
        // Clamped pixels (a channel at 255) show the exposure's clamp is the tonemap's.
        uint32_t clamped = 0;
        for (size_t i = 0; i < display.result.display.bytes.size(); i += 4)
            clamped += int(display.result.display.bytes[i]) == 255;
        std::printf("  %-28s max %d/255, %u of %u pixels differ, %u with red clamped\n", c.label,
                    d.maxChannel, d.pixels,
                    hdr.result.display.width * hdr.result.display.height, clamped);
        EXPECT_LE(d.maxChannel, 1) << c.label;
    }
}

} // namespace
} // namespace texel::test
