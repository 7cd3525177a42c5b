#pragma once
// Comparing two images numerically, for tests that check GPU output against a CPU reference
// or a stored golden image.
#include "engine/core/image_data.h"

#include <cstdint>
#include <string>

namespace texel {

// Differences over all channels of all compared pixels, on values in [0,1] as stored
// (U8 = value / 255, no sRGB decoding, so two sRGB images compare as encoded bytes).
struct ImageDiff {
    double maxAbs = 0.0;       // largest |a - b| of any channel (infinite if only one is NaN)
    double rmse = 0.0;         // root mean square of the channel differences
    double psnr = 0.0;         // 20 log10(1 / rmse) dB, peak 1; +infinity when identical
    double fractionOver = 0.0; // fraction of compared pixels with some channel |a - b| > threshold
    uint32_t worstX = 0, worstY = 0; // pixel holding maxAbs (first one found)
    double threshold = 0.0;          // the threshold fractionOver used
    uint64_t pixelsCompared = 0;     // pixels not excluded by the mask
};

// a and b must have the same width, height and channel count (types may differ), else Error.
// mask (optional, same width and height, any type/channels): only pixels whose first channel
// is above 0.5 are compared.
ImageDiff compareImages(const ImageData& a, const ImageData& b, double threshold,
                        const ImageData* mask = nullptr);

// One line for test logs, e.g.
// "max |diff| 0.0235 at (12, 7), RMSE 0.00412, PSNR 47.7 dB, 0.31% of 4096 pixels over 0.01".
std::string describe(const ImageDiff& diff);

// An 8-bit RGB picture of |a - b| * gain (clamped) for saving next to a failed test: gray
// inputs give gray, RGB(A) give per-channel colors; an alpha difference brightens all three.
ImageData differenceImage(const ImageData& a, const ImageData& b, double gain = 1.0);

} // namespace texel
