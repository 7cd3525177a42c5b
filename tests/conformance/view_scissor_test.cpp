// The main view clipped to the part of the picture that is seen (RenderRequest::visible, the
// addFrame option texel-view uses beside its opaque docked panel): every pass of the view draws
// only inside the rectangle (PassBuilder::scissor), the camera unchanged. Inside it the picture
// must equal the unclipped frame's byte for byte; outside it nothing may be drawn: the target
// keeps its clear colour there (the display with direct display, the HDR target otherwise), so
// a pass that ignored the scissor would show as geometry outside. Every built-in scene, both
// display paths.
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace texel::test {
namespace {

class ViewScissor : public GpuTest {};

constexpr uint32_t kWidth = 96, kHeight = 64, kLeft = 37; // visible: x >= kLeft

bool inside(uint32_t x) {
    return x >= kLeft;
}

// Pixels inside that differ between a and b; pixels outside that differ from the first one
// outside (`outsideMixed`).
struct Count {
    uint32_t insideDiffer = 0, outsideMixed = 0;
};
Count count(const ImageData& clipped, const ImageData& full) {
    Count c;
    const size_t px = clipped.pixelSize();
    const std::byte* first = clipped.bytes.data(); // (0, 0) is outside
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const size_t at = (size_t(y) * kWidth + x) * px;
            if (inside(x))
                c.insideDiffer += std::memcmp(&clipped.bytes[at], &full.bytes[at], px) != 0;
            else
                c.outsideMixed += std::memcmp(&clipped.bytes[at], first, px) != 0;
        }
    return c;
}

TEST_F(ViewScissor, EveryBuiltInSceneDrawsOnlyTheVisiblePartAndTheSamePixelsThere) {
    const std::vector<std::string> small = {"output.width=" + std::to_string(kWidth),
                                            "output.height=" + std::to_string(kHeight)};
    RenderRequest clip;
    clip.visible = VkRect2D{{int32_t(kLeft), 0}, {kWidth - kLeft, kHeight}};
    // Each scene on its own path (direct display where it qualifies, else tonemapped), and two
    // that qualify tonemapped too.
    std::vector<std::pair<std::string, bool>> runs;
    for (const std::string& name : builtinSceneNames())
        runs.push_back({name, true});
    runs.push_back({"default", false});
    runs.push_back({"parallax-wall", false});
    for (const auto& [name, direct] : runs) {
        const Scene scene = loadScene(name, small);
        FrameRendererOptions options;
        options.directDisplay = direct;
        FrameRenderer renderer(ctx(), allocator(), scene, kDisplayFormat, options);
        const bool hdrPath = !renderer.drawsDisplayDirectly();
        RenderRequest full, clipped = clip;
        full.readHdr = clipped.readHdr = hdrPath;
        const RenderResult a = renderer.render(full), b = renderer.render(clipped);
        const Count display = count(b.display, a.display);
        // With direct display the display itself is the view's target; tonemapped, what lies
        // outside is undefined (the panel hides it), so the HDR target is checked.
        const Count target = hdrPath ? count(b.hdr, a.hdr) : display;
        std::printf("  %-22s %-6s inside: %u pixels differ; outside: %u not the clear colour\n",
                    name.c_str(), hdrPath ? "HDR" : "direct", display.insideDiffer,
                    target.outsideMixed);
        EXPECT_EQ(display.insideDiffer, 0u) << name;
        EXPECT_EQ(target.insideDiffer, 0u) << name;
        EXPECT_EQ(target.outsideMixed, 0u) << name << ": something drew outside the scissor";
    }
}

} // namespace
} // namespace texel::test
