#pragma once
// The main view clipped to the part of the picture that is seen (RenderRequest::visible, the
// addFrame option texel-view uses beside its opaque docked panel): every pass of the view draws
// only inside the rectangle (PassBuilder::scissor), the camera unchanged. Inside it the picture
// must equal the unclipped frame's byte for byte; outside it nothing may be drawn: the target
// keeps its clear colour there (the display with direct display, the HDR target otherwise), so
// a pass that ignored the scissor would show as geometry outside.
//
// Checked for every built-in scene on both display paths inside DirectDisplay's every-scene test
// (direct_display_test.cpp), on the renderers it builds anyway: a test of its own building each
// scene's pipelines once more cost 90 s of the suite's 2 cores (CI, 2026-12-25).
#include "passes/frame/frame_renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace texel::test {

// The frames this check is made on: 96x64, seen from x = 37 on.
constexpr uint32_t kScissorWidth = 96, kScissorHeight = 64, kScissorLeft = 37;

// Pixels inside that differ between `clipped` and `full`; pixels outside that differ from the
// first one outside (`outsideMixed`).
struct ScissorCount {
    uint32_t insideDiffer = 0, outsideMixed = 0;
};
inline ScissorCount scissorCount(const ImageData& clipped, const ImageData& full) {
    ScissorCount c;
    const size_t px = clipped.pixelSize();
    const std::byte* first = clipped.bytes.data(); // (0, 0) is outside
    for (uint32_t y = 0; y < kScissorHeight; ++y)
        for (uint32_t x = 0; x < kScissorWidth; ++x) {
            const size_t at = (size_t(y) * kScissorWidth + x) * px;
            if (x >= kScissorLeft)
                c.insideDiffer += std::memcmp(&clipped.bytes[at], &full.bytes[at], px) != 0;
            else
                c.outsideMixed += std::memcmp(&clipped.bytes[at], first, px) != 0;
        }
    return c;
}

// `renderer` (a 96x64 frame) rendered whole and clipped to x >= kScissorLeft: inside the same
// pixels, outside the clear colour. With direct display the display itself is the view's
// target; tonemapped, what lies outside is undefined (the panel hides it), so the HDR target is
// checked.
inline void expectDrawsOnlyTheVisiblePart(FrameRenderer& renderer, const std::string& name) {
    const bool hdrPath = !renderer.drawsDisplayDirectly();
    RenderRequest full, clipped;
    clipped.visible =
        VkRect2D{{int32_t(kScissorLeft), 0}, {kScissorWidth - kScissorLeft, kScissorHeight}};
    full.readHdr = clipped.readHdr = hdrPath;
    const RenderResult a = renderer.render(full), b = renderer.render(clipped);
    ASSERT_EQ(a.display.width, kScissorWidth) << name;
    ASSERT_EQ(a.display.height, kScissorHeight) << name;
    const ScissorCount display = scissorCount(b.display, a.display);
    const ScissorCount target = hdrPath ? scissorCount(b.hdr, a.hdr) : display;
    std::printf("  %-22s %-6s clipped: inside %u pixels differ; outside %u not the clear colour\n",
                name.c_str(), hdrPath ? "HDR" : "direct", display.insideDiffer,
                target.outsideMixed);
    EXPECT_EQ(display.insideDiffer, 0u) << name;
    EXPECT_EQ(target.insideDiffer, 0u) << name;
    EXPECT_EQ(target.outsideMixed, 0u) << name << ": something drew outside the scissor";
}

} // namespace texel::test
