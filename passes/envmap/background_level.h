#pragma once
// Whether a view shows the environment's cube faces magnified at every pixel, so that the
// background pass (background_pass.h) may read the faces through a view of level 0 alone.
// Where the implicit level of detail is <= 0 everywhere, a trilinear tap of the full chain reads
// level 0 with the magnification filter (bilinear), which is what a one-level view gives: the
// same texels and weights, the same picture. On llvmpipe the one-level view is a cheaper shader
// variant (no level of detail is computed at all): ~20 % of the pass (BENCHMARKS.md, the
// background's ablation).
#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <cstdint>

namespace texel {

// Texels of level 0 per pixel, at most, over the view (the ratio whose log2 is the implicit
// level of detail): the face coordinate's one-pixel differences, as a rasterizer takes them, at
// every `step`-th pixel (step grows with the view so that at most ~4k points are evaluated:
// ~0.1 ms of CPU a view at 1280x720), the largest.
// `viewProj` maps world directions (w = 0) to clip space as the background's vertex stage does;
// `rotation` is the environment's (cos, sin) about +y (EnvironmentUniforms::rotation).
float backgroundTexelsPerPixel(const glm::mat4& viewProj, VkExtent2D extent, uint32_t faceSize,
                               glm::vec2 rotation);

// The sampled maximum must stay under 1 by this factor: between sample points the ratio can be
// larger than at them (by up to ~7 % over the sampling step at the focal lengths of real
// views, ~14 % in tiny ones; tests/unit/techniques/background_level_test.cpp checks it
// against every pixel).
constexpr float kBackgroundMagnifiedBound = 0.85f;

inline bool backgroundMagnified(const glm::mat4& viewProj, VkExtent2D extent, uint32_t faceSize,
                                glm::vec2 rotation) {
    return backgroundTexelsPerPixel(viewProj, extent, faceSize, rotation) <=
           kBackgroundMagnifiedBound;
}

} // namespace texel
