#pragma once
// A CPU box-filtered mip chain and trilinear sampling over it: the reference for GPU mip
// generation and for LINEAR/LINEAR (trilinear) sampling.
#include "engine/core/image_data.h"
#include "engine/reference/sampling.h"

#include <vector>

namespace texel {

// levels[0] is the source as F32 with the source's channel count; level k+1 is
// max(1, floor(size_k / 2)) in each axis (Vulkan's mip size rule), down to 1x1.
struct MipChain {
    std::vector<ImageData> levels;
    uint32_t levelCount() const { return static_cast<uint32_t>(levels.size()); }
};

// Builds the full chain with an area-weighted box filter: each texel of level k+1 is the mean of
// level k over the rectangle it covers, texels partly covered weighted by the covered fraction.
// For even sizes that is exactly the 2x2 average; for an odd size n -> floor(n/2) each
// destination texel covers n / floor(n/2) (between 2 and 3) source texels, so no source row or
// column is ignored. All channels, alpha included, are averaged independently (not premultiplied).
// The input must be linear (see requireLinearImage).
MipChain buildMipChain(const ImageData& linearImage);

// Number of levels of a full chain for a width x height image: floor(log2(max)) + 1.
uint32_t mipLevelCount(uint32_t width, uint32_t height);

// Vulkan LINEAR filter with LINEAR mipmap mode at an explicit level of detail:
// lod clamped to [0, levelCount-1], d = floor(lod), result = lerp(bilinear(level d),
// bilinear(level d+1), lod - d) (level d+1 clamped to the last level).
glm::vec4 sampleTrilinear(const MipChain& chain, glm::vec2 uv, float lod, Wrap wrap = Wrap::Repeat);

} // namespace texel
