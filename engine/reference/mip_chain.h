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

// How one level of a stored chain is reduced from the level above it.
enum class MipReduce {
    Box,      // the area-weighted box of buildMipChain
    Lanczos2, // Lanczos-windowed sinc (a = 2) stretched by the size ratio, clamp to edge
    Min,      // min / max over the texels the box touches (height-map bound chains)
    Max,
};

// A chain as a GPU generator stores it: every level in level0's pixel type and colour space,
// each computed from the previous *stored* level (decode sRGB -> filter in double -> encode ->
// round to nearest), so it goes through the same quantization as a GPU chain. 8-bit sRGB is
// decoded and re-encoded (RGB; alpha is linear). Channels 1-4; levels[0] is a copy of level0.
std::vector<ImageData> buildStoredMipChain(const ImageData& level0, MipReduce reduce);
// One step of that chain: the next (stored) level of `level`.
ImageData reduceStoredLevel(const ImageData& level, MipReduce reduce);

// Number of levels of a full chain for a width x height image: floor(log2(max)) + 1.
uint32_t mipLevelCount(uint32_t width, uint32_t height);

// Vulkan LINEAR filter with LINEAR mipmap mode at an explicit level of detail:
// lod clamped to [0, levelCount-1], d = floor(lod), result = lerp(bilinear(level d),
// bilinear(level d+1), lod - d) (level d+1 clamped to the last level).
glm::vec4 sampleTrilinear(const MipChain& chain, glm::vec2 uv, float lod, Wrap wrap = Wrap::Repeat);

} // namespace texel
