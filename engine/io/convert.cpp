#include "engine/io/convert.h"

#include "engine/core/error.h"
#include "engine/io/color.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace texel {
namespace {

// 8-bit sRGB decode is hot (every texel of every color map), so it goes through a table.
const std::array<float, 256>& srgbDecodeTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i)
            t[i] = srgbToLinear(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table;
}

uint8_t quantize(float v) {
    if (!(v > 0.0f)) // also catches NaN
        return 0;
    if (v >= 1.0f) return 255;
    return static_cast<uint8_t>(std::lround(v * 255.0f));
}

// Which source channel feeds target channel `o`; -1 means "constant 1" (a missing alpha).
int sourceChannel(uint32_t srcChannels, uint32_t dstChannels, uint32_t o) {
    if (isAlphaChannel(dstChannels, o)) return srcChannels == 2 ? 1 : srcChannels == 4 ? 3 : -1;
    if (srcChannels <= 2) // gray (+alpha): every color channel is the gray value
        return 0;
    return static_cast<int>(o); // o < 3 here, and the source has r, g, b
}

} // namespace

void checkImage(const ImageData& img, const char* what) {
    if (img.channels < 1 || img.channels > 4)
        throw Error(std::string(what) + ": " + std::to_string(img.channels) +
                    " channels (expected 1-4)");
    if (img.bytes.size() != img.byteSize())
        throw Error(std::string(what) + ": holds " + std::to_string(img.bytes.size()) + " bytes, " +
                    std::to_string(img.width) + "x" + std::to_string(img.height) + " needs " +
                    std::to_string(img.byteSize()));
}

float readLinear(const ImageData& img, uint32_t x, uint32_t y, uint32_t c) {
    size_t i = (static_cast<size_t>(y) * img.width + x) * img.channels + c;
    switch (img.type) {
    case PixelType::U8: {
        uint8_t b = img.data<uint8_t>()[i];
        if (img.colorSpace == ColorSpace::SRGB && !isAlphaChannel(img.channels, c))
            return srgbDecodeTable()[b];
        return static_cast<float>(b) / 255.0f;
    }
    case PixelType::F16:
        return halfToFloat(img.data<uint16_t>()[i]);
    case PixelType::F32:
        return img.data<float>()[i];
    }
    return 0.0f;
}

ImageData convert(const ImageData& img, PixelType type, ColorSpace colorSpace, uint32_t channels) {
    checkImage(img, "convert");
    if (channels == 0) channels = img.channels;
    if (channels > 4)
        throw Error("convert: " + std::to_string(channels) + " channels requested (expected 0-4)");
    ImageData out = ImageData::make(img.width, img.height, channels, type, colorSpace);
    // Bytes that already mean the same thing are copied, so U8 -> U8 is exact.
    bool sameU8 =
        img.type == PixelType::U8 && type == PixelType::U8 && img.colorSpace == colorSpace;
    bool sameF16 = img.type == PixelType::F16 && type == PixelType::F16;
    std::array<int, 4> from{};
    for (uint32_t o = 0; o < channels; ++o)
        from[o] = sourceChannel(img.channels, channels, o);

    for (uint32_t y = 0; y < img.height; ++y) {
        for (uint32_t x = 0; x < img.width; ++x) {
            size_t pixel = static_cast<size_t>(y) * img.width + x;
            for (uint32_t o = 0; o < channels; ++o) {
                size_t di = pixel * channels + o;
                int s = from[o];
                if (s >= 0 && sameU8) {
                    out.data<uint8_t>()[di] = img.data<uint8_t>()[pixel * img.channels + s];
                    continue;
                }
                if (s >= 0 && sameF16) {
                    out.data<uint16_t>()[di] = img.data<uint16_t>()[pixel * img.channels + s];
                    continue;
                }
                float v = s < 0 ? 1.0f : readLinear(img, x, y, static_cast<uint32_t>(s));
                switch (type) {
                case PixelType::U8:
                    if (colorSpace == ColorSpace::SRGB && !isAlphaChannel(channels, o))
                        v = linearToSrgb(std::clamp(v, 0.0f, 1.0f));
                    out.data<uint8_t>()[di] = quantize(v);
                    break;
                case PixelType::F16:
                    // Saturated: beyond +-65504 a half is infinite, a texel the loader
                    // would have refused had the file held it (an HDR sun easily exceeds it).
                    out.data<uint16_t>()[di] = floatToHalf(std::clamp(v, -65504.0f, 65504.0f));
                    break;
                case PixelType::F32:
                    out.data<float>()[di] = v;
                    break;
                }
            }
        }
    }
    return out;
}

} // namespace texel
