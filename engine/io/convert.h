#pragma once
// Conversion of an ImageData between pixel types, color spaces and channel counts.
//
// Meaning of values (the rule used everywhere in engine/io):
//  - U8 values are encoded: colorSpace SRGB means sRGB-encoded (color maps), Linear means the
//    byte is the value itself / 255 (height, normal, mask maps).
//  - F16/F32 values are always linear (never sRGB-encoded). Their colorSpace is only a label
//    saying how they are to be encoded if quantized to 8 bits (SRGB: with the sRGB OETF).
// Alpha (channel 2 of 2, channel 4 of 4) is never sRGB-encoded.
//
// Channel changes: gray (1) -> RGB replicates, a missing alpha becomes 1, extra channels are
// dropped (RGB -> gray keeps red; no luminance weighting, so data maps survive unchanged).
#include "engine/core/image_data.h"

namespace texel {

// Returns img as (type, colorSpace, channels); channels 0 keeps img.channels.
// Float -> U8 clamps to [0,1] and rounds to nearest; NaN becomes 0. Float -> F16 saturates at
// +-65504, the largest finite half, so a finite texel never becomes infinite.
// Throws Error when img is inconsistent (bytes size, channels outside 1-4).
ImageData convert(const ImageData& img, PixelType type, ColorSpace colorSpace,
                  uint32_t channels = 0);

// Reads channel c of pixel (x,y) as a linear value (U8 sRGB decoded, U8 linear / 255).
float readLinear(const ImageData& img, uint32_t x, uint32_t y, uint32_t c);

// True when channel c of an image with `channels` channels is alpha.
inline bool isAlphaChannel(uint32_t channels, uint32_t c) {
    return (channels == 2 && c == 1) || (channels == 4 && c == 3);
}

// Throws Error if img's fields and byte count disagree; `what` names the image in the message.
void checkImage(const ImageData& img, const char* what);

} // namespace texel
