#include "engine/io/load_pattern.h"

#include "engine/io/convert.h"
#include "engine/io/load_image.h"

namespace texel {

ImageData loadPatternImage(const std::filesystem::path& path, uint32_t maxDimension) {
    LoadOptions data;
    data.type = PixelType::F32;
    data.colorSpace = ColorSpace::Linear;
    data.fileIsSRGB = false; // value / max, as a height map reads
    data.maxDimension = maxDimension;
    const ImageData raw = loadImage(path, data);
    const bool hasAlpha = raw.channels == 2 || raw.channels == 4;
    ImageData out = ImageData::make(raw.width, raw.height, 4, PixelType::F32, ColorSpace::SRGB);
    float* o = out.data<float>();
    const size_t n = size_t(raw.width) * raw.height;
    if (!hasAlpha) {
        const float* v = raw.data<float>();
        for (size_t p = 0; p < n; ++p) {
            o[4 * p + 0] = o[4 * p + 1] = o[4 * p + 2] = 1.0f;
            o[4 * p + 3] = v[p * raw.channels];
        }
        return out;
    }
    // The colour is a colour: read again with integer files sRGB-decoded (alpha never is).
    LoadOptions color = data;
    color.colorSpace = ColorSpace::SRGB;
    color.fileIsSRGB.reset();
    color.channels = 4; // gray + alpha -> gray replicated, alpha kept
    ImageData rgba = loadImage(path, color);
    rgba.colorSpace = ColorSpace::SRGB; // a label: encode RGB with the sRGB OETF when quantized
    return rgba;
}

ImageData patternTexture(const ImageData& pattern) {
    return convert(pattern, PixelType::U8, ColorSpace::SRGB, 4);
}

} // namespace texel
