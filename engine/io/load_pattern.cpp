#include "engine/io/load_pattern.h"

#include "engine/io/load_image.h"

namespace texel {

ImageData loadPatternImage(const std::filesystem::path& path, uint32_t maxDimension) {
    LoadOptions options;
    options.type = PixelType::U8;
    options.maxDimension = maxDimension;
    // An unreadable header is left to loadImage to name; read as a file without alpha.
    const uint32_t channels = imageChannels(path).value_or(1);
    if (channels == 2 || channels == 4) {
        // The colour is a colour (an integer file's sRGB bytes as stored, a float file's linear
        // values encoded), gray replicated; alpha as stored, never encoded.
        options.colorSpace = ColorSpace::SRGB;
        options.channels = 4;
        return loadImage(path, options);
    }
    // No alpha channel: alpha is the first channel read as data, value / max (not decoded).
    options.colorSpace = ColorSpace::Linear;
    options.fileIsSRGB = false;
    const ImageData raw = loadImage(path, options);
    ImageData out = ImageData::make(raw.width, raw.height, 4, PixelType::U8, ColorSpace::SRGB);
    const uint8_t* v = raw.data<uint8_t>();
    uint8_t* o = out.data<uint8_t>();
    const size_t n = size_t(raw.width) * raw.height;
    for (size_t p = 0; p < n; ++p) {
        o[4 * p + 0] = o[4 * p + 1] = o[4 * p + 2] = 255;
        o[4 * p + 3] = v[p * raw.channels];
    }
    return out;
}

} // namespace texel
