#pragma once
// Textures made up for tests. A small random sRGB image, magnified on screen, makes bilinear
// weights matter everywhere and shows any mirror, transpose or offset of a mapping.
#include "engine/core/image_data.h"

#include <random>

namespace texel::test {

inline ImageData randomTexture(uint32_t size, uint32_t seed) {
    ImageData img = ImageData::make(size, size, 4, PixelType::U8, ColorSpace::SRGB);
    std::mt19937 rng(seed);
    for (size_t i = 0; i < img.bytes.size(); ++i)
        img.bytes[i] = std::byte(i % 4 == 3 ? 255 : rng() % 256);
    return img;
}

} // namespace texel::test
