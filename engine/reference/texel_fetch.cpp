#include "engine/reference/texel_fetch.h"

#include "engine/core/error.h"

#include <glm/gtc/packing.hpp>

#include <string>

namespace texel {

glm::vec4 fetchTexel(const ImageData& image, uint32_t x, uint32_t y) {
    glm::vec4 out(0.0f, 0.0f, 0.0f, 1.0f);
    size_t i = (static_cast<size_t>(y) * image.width + x) * image.channels;
    for (uint32_t c = 0; c < image.channels && c < 4; ++c) {
        switch (image.type) {
        case PixelType::U8:
            out[c] = static_cast<float>(image.data<uint8_t>()[i + c]) / 255.0f;
            break;
        case PixelType::F16:
            out[c] = glm::unpackHalf1x16(image.data<uint16_t>()[i + c]);
            break;
        case PixelType::F32:
            out[c] = image.data<float>()[i + c];
            break;
        }
    }
    return out;
}

ImageData toFloatRGBA(const ImageData& image) {
    ImageData out =
        ImageData::make(image.width, image.height, 4, PixelType::F32, ColorSpace::Linear);
    glm::vec4* px = out.data<glm::vec4>();
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            px[static_cast<size_t>(y) * image.width + x] = fetchTexel(image, x, y);
    return out;
}

void requireLinearImage(const ImageData& image, const char* what) {
    if (image.channels < 1 || image.channels > 4 || image.bytes.size() != image.byteSize())
        throw Error(std::string(what) + ": inconsistent image (" + std::to_string(image.width) +
                    "x" + std::to_string(image.height) + "x" + std::to_string(image.channels) +
                    ", " + std::to_string(image.bytes.size()) + " bytes)");
    if (image.empty()) throw Error(std::string(what) + ": empty image");
    if (image.type == PixelType::U8 && image.colorSpace == ColorSpace::SRGB)
        throw Error(std::string(what) + ": sRGB-encoded 8-bit image; convert it to linear first");
}

} // namespace texel
