#pragma once
// Reading texels of an ImageData as the float RGBA a Vulkan shader would see from an
// unfiltered fetch, for the CPU references. Deliberately independent of engine/io and of the
// shaders: conformance tests compare GPU output against this code.
#include "engine/core/image_data.h"

#include <glm/glm.hpp>

namespace texel {

// Texel (x, y) as RGBA. Missing components follow Vulkan's rule for formats with fewer
// components: G and B become 0, A becomes 1 (so a 1-channel image reads as (r, 0, 0, 1)).
// U8 reads as value / 255 without any sRGB decoding; F16/F32 read as stored.
glm::vec4 fetchTexel(const ImageData& image, uint32_t x, uint32_t y);

// A float RGBA image the size of `image` holding fetchTexel of every texel.
ImageData toFloatRGBA(const ImageData& image);

// Throws Error unless image is a filterable "linear float" input: F16, F32 or U8 Linear with
// a consistent byte count. U8 SRGB is refused: decode it first (texel::convert in engine/io).
void requireLinearImage(const ImageData& image, const char* what);

} // namespace texel
