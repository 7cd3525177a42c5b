#pragma once
// Summed-area tables on the CPU, exact: the reference for the GPU SAT pass (passes/sat).
// S(x, y) = sum over x' <= x, y' <= y, per channel, row-major, the image's channel count.
#include "engine/core/image_data.h"

#include <cstdint>
#include <vector>

namespace texel {

// 8-bit images: the stored byte values (no sRGB decoding), summed in uint64.
std::vector<uint64_t> satInteger(const ImageData& image);
// Any image: the values fetchTexel reads, summed in double.
std::vector<double> satDouble(const ImageData& image);

// Sum over the inclusive rectangle [x0, x1] x [y0, y1] of channel `c` from a table of `channels`
// values per texel and row width `width` (Crow 1984: four lookups).
template <class T>
T satBoxSum(const std::vector<T>& sat, uint32_t width, uint32_t channels, uint32_t c, uint32_t x0,
            uint32_t y0, uint32_t x1, uint32_t y1) {
    auto at = [&](int64_t x, int64_t y) -> T {
        return x < 0 || y < 0 ? T(0) : sat[(size_t(y) * width + size_t(x)) * channels + c];
    };
    return at(x1, y1) - at(int64_t(x0) - 1, y1) - at(x1, int64_t(y0) - 1) +
           at(int64_t(x0) - 1, int64_t(y0) - 1);
}

} // namespace texel
