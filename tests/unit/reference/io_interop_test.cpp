// The references read images produced by engine/io: a PNG loaded as float must sample like the
// sRGB-decoded bytes.
#include "engine/io/color.h"
#include "engine/io/convert.h"
#include "engine/reference/compare.h"
#include "engine/reference/sampling.h"

#include <gtest/gtest.h>

using namespace texel;

TEST(ReferenceIo, SrgbColorMapSamplesLinearly) {
    ImageData u8 = ImageData::make(2, 1, 3, PixelType::U8, ColorSpace::SRGB);
    for (int i = 0; i < 3; ++i) {
        u8.data<uint8_t>()[i] = 0;
        u8.data<uint8_t>()[3 + i] = 255;
    }
    ImageData lin = convert(u8, PixelType::F32, ColorSpace::Linear);
    // Halfway between black and white in linear light is 0.5, not the decoded byte mean.
    glm::vec4 mid = sampleBilinear(lin, {0.5f, 0.5f}, Wrap::ClampToEdge);
    EXPECT_FLOAT_EQ(mid.r, 0.5f);
    EXPECT_FLOAT_EQ(mid.a, 1.0f);
    ImageData half = convert(lin, PixelType::F16, ColorSpace::Linear);
    EXPECT_EQ(compareImages(lin, half, 0.0).maxAbs, 0.0); // 0 and 1 are exact in half
}
