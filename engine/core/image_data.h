#pragma once
// A CPU image: tightly packed rows of 1-4 channels in 8-bit, 16-bit float or 32-bit float.
// It is what files load into, what the GPU uploads from and reads back into, and what CPU
// references compute on. The color space says how 8-bit values are to be read:
// color maps are sRGB, height/normal maps and HDR images are linear.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace texel {

enum class PixelType { U8, F16, F32 };
enum class ColorSpace { Linear, SRGB };

struct ImageData {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 4;
    PixelType type = PixelType::U8;
    ColorSpace colorSpace = ColorSpace::Linear;
    std::vector<std::byte> bytes;

    static size_t typeSize(PixelType t) {
        return t == PixelType::U8 ? 1 : t == PixelType::F16 ? 2 : 4;
    }
    size_t pixelSize() const { return typeSize(type) * channels; }
    size_t rowSize() const { return pixelSize() * width; }
    size_t byteSize() const { return rowSize() * height; }
    bool empty() const { return width == 0 || height == 0; }

    static ImageData make(uint32_t w, uint32_t h, uint32_t c, PixelType t, ColorSpace cs) {
        ImageData img{w, h, c, t, cs, {}};
        img.bytes.resize(img.byteSize());
        return img;
    }
    template <class T> T* data() { return reinterpret_cast<T*>(bytes.data()); }
    template <class T> const T* data() const { return reinterpret_cast<const T*>(bytes.data()); }
};

} // namespace texel
