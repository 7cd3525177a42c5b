#pragma once
// The part of the window the panel leaves visible. The panel is opaque (window background alpha
// 1, no rounding), so the scene's pixels under it are never seen: when the rest of the window is
// one rectangle, the frame's main view draws only there (FrameRenderer::addFrame's `visible`, a
// scissor) and the hidden pixels are not shaded. The camera does not change, so the pixels drawn
// equal the whole frame's.
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace texel {

// An opaque window's rectangle in framebuffer pixels, [x0, x1) x [y0, y1).
struct CoverRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// What `extent` shows beside `cover` when that is one rectangle: the cover spans the whole
// height from the left or right edge, or the whole width from the top or bottom edge. Else none
// (a floating or collapsed panel: draw everything). The visible rectangle overlaps the cover by
// a pixel on its side, so a fractional edge never leaves a pixel neither drawn nor covered (ImGui
// fills a pixel when its centre is inside the rectangle).
inline std::optional<VkRect2D> uncoveredArea(const CoverRect& cover, VkExtent2D extent) {
    const float w = float(extent.width), h = float(extent.height);
    const bool fullHeight = cover.y0 <= 0 && cover.y1 >= h,
               fullWidth = cover.x0 <= 0 && cover.x1 >= w;
    const auto clampTo = [](float v, uint32_t max) {
        return uint32_t(std::clamp(v, 0.0f, float(max)));
    };
    if (fullHeight && cover.x0 <= 0 && cover.x1 < w) { // docked left: the right part
        const uint32_t x = clampTo(std::floor(cover.x1) - 1, extent.width);
        return VkRect2D{{int32_t(x), 0}, {extent.width - x, extent.height}};
    }
    if (fullHeight && cover.x1 >= w && cover.x0 > 0) { // docked right: the left part
        return VkRect2D{{0, 0}, {clampTo(std::ceil(cover.x0) + 1, extent.width), extent.height}};
    }
    if (fullWidth && cover.y0 <= 0 && cover.y1 < h) { // docked top: the part below
        const uint32_t y = clampTo(std::floor(cover.y1) - 1, extent.height);
        return VkRect2D{{0, int32_t(y)}, {extent.width, extent.height - y}};
    }
    if (fullWidth && cover.y1 >= h && cover.y0 > 0) { // docked bottom: the part above
        return VkRect2D{{0, 0}, {extent.width, clampTo(std::ceil(cover.y0) + 1, extent.height)}};
    }
    if (fullHeight && fullWidth) return VkRect2D{{0, 0}, {0, 0}}; // nothing visible
    return std::nullopt;
}

} // namespace texel
