#include "engine/reference/sat.h"

#include "engine/core/error.h"
#include "engine/reference/texel_fetch.h"

namespace texel {
namespace {

template <class T, class Value> std::vector<T> scan(const ImageData& img, Value value) {
    if (img.empty() || img.bytes.size() != img.byteSize())
        throw Error("summed-area table reference: empty or inconsistent image");
    const uint32_t w = img.width, h = img.height, c = img.channels;
    std::vector<T> sat(size_t(w) * h * c);
    std::vector<T> row(c);
    for (uint32_t y = 0; y < h; ++y) {
        std::fill(row.begin(), row.end(), T(0));
        for (uint32_t x = 0; x < w; ++x)
            for (uint32_t k = 0; k < c; ++k) {
                const size_t i = (size_t(y) * w + x) * c + k;
                row[k] += value(x, y, k);
                sat[i] = row[k] + (y ? sat[i - size_t(w) * c] : T(0));
            }
    }
    return sat;
}

} // namespace

std::vector<uint64_t> satInteger(const ImageData& img) {
    if (img.type != PixelType::U8) throw Error("satInteger: the image is not 8-bit");
    const uint8_t* p = img.data<uint8_t>();
    return scan<uint64_t>(img, [&](uint32_t x, uint32_t y, uint32_t k) {
        return uint64_t(p[(size_t(y) * img.width + x) * img.channels + k]);
    });
}

std::vector<double> satDouble(const ImageData& img) {
    return scan<double>(
        img, [&](uint32_t x, uint32_t y, uint32_t k) { return double(fetchTexel(img, x, y)[k]); });
}

} // namespace texel
