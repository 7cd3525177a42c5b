#include "engine/core/error.h"
#include "engine/io/color.h"
#include "engine/io/convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace texel;

TEST(IoTestColor, SrgbSpotValues) {
    EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-6f);
    EXPECT_EQ(srgbToLinear(0.0f), 0.0f);
    EXPECT_NEAR(srgbToLinear(1.0f), 1.0f, 1e-7f);
    // The linear segment below 0.04045 (a pure 2.2 gamma would give 0.00059 here).
    EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-9f);
    EXPECT_NEAR(linearToSrgb(0.214041f), 0.5f, 1e-6f);
    EXPECT_NEAR(linearToSrgb(0.18f), 0.461356f, 1e-6f);
}

TEST(IoTestColor, SrgbRoundTripsEvery8BitValue) {
    for (int i = 0; i < 256; ++i) {
        float e = i / 255.0f;
        EXPECT_EQ(std::lround(linearToSrgb(srgbToLinear(e)) * 255.0f), i) << i;
    }
}

TEST(IoTestColor, HalfConversion) {
    EXPECT_EQ(floatToHalf(1.0f), 0x3c00);
    EXPECT_EQ(floatToHalf(-2.0f), 0xc000);
    EXPECT_EQ(halfToFloat(0x3555), 0.333251953125f);
    EXPECT_EQ(halfToFloat(0x7bff), 65504.0f);
    EXPECT_TRUE(std::isinf(halfToFloat(floatToHalf(1e6f))));
}

namespace {
ImageData grayU8(std::initializer_list<uint8_t> values, ColorSpace cs) {
    ImageData img = ImageData::make(static_cast<uint32_t>(values.size()), 1, 1, PixelType::U8, cs);
    std::memcpy(img.bytes.data(), values.begin(), values.size());
    return img;
}
} // namespace

TEST(IoTestConvert, GrayToRgbaExpandsAndAddsOpaqueAlpha) {
    ImageData g = grayU8({0, 128, 255}, ColorSpace::SRGB);
    ImageData rgba = convert(g, PixelType::U8, ColorSpace::SRGB, 4);
    ASSERT_EQ(rgba.channels, 4u);
    const uint8_t* p = rgba.data<uint8_t>();
    for (int x = 0; x < 3; ++x) {
        EXPECT_EQ(p[x * 4 + 0], g.data<uint8_t>()[x]);
        EXPECT_EQ(p[x * 4 + 1], g.data<uint8_t>()[x]);
        EXPECT_EQ(p[x * 4 + 2], g.data<uint8_t>()[x]);
        EXPECT_EQ(p[x * 4 + 3], 255);
    }
}

TEST(IoTestConvert, SrgbBytesToFloatAreLinearized) {
    ImageData g = grayU8({0, 128, 255}, ColorSpace::SRGB);
    ImageData f = convert(g, PixelType::F32, ColorSpace::Linear, 2);
    const float* p = f.data<float>();
    EXPECT_NEAR(p[2], srgbToLinear(128 / 255.0f), 1e-7f);
    EXPECT_NEAR(p[2], 0.2158605f, 1e-6f);
    EXPECT_EQ(p[4], 1.0f);
    EXPECT_EQ(p[1], 1.0f); // added alpha is exactly 1, not sRGB-decoded
}

TEST(IoTestConvert, LinearBytesToFloatAreNotLinearized) {
    ImageData g = grayU8({128}, ColorSpace::Linear);
    ImageData f = convert(g, PixelType::F32, ColorSpace::Linear);
    EXPECT_FLOAT_EQ(f.data<float>()[0], 128 / 255.0f);
}

TEST(IoTestConvert, AlphaIsNeverSrgbEncoded) {
    ImageData f = ImageData::make(1, 1, 4, PixelType::F32, ColorSpace::Linear);
    float v[4] = {0.2158605f, 0.0f, 2.0f, 0.5f};
    std::memcpy(f.bytes.data(), v, sizeof v);
    ImageData u = convert(f, PixelType::U8, ColorSpace::SRGB);
    const uint8_t* p = u.data<uint8_t>();
    EXPECT_EQ(p[0], 128); // decoded 128/255, encoded back
    EXPECT_EQ(p[1], 0);
    EXPECT_EQ(p[2], 255); // clamped
    EXPECT_EQ(p[3], 128); // alpha 0.5 quantized directly
}

TEST(IoTestConvert, DropsExtraChannelsAndRejectsBadImages) {
    ImageData f = ImageData::make(1, 1, 4, PixelType::F32, ColorSpace::Linear);
    float v[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    std::memcpy(f.bytes.data(), v, sizeof v);
    ImageData one = convert(f, PixelType::F16, ColorSpace::Linear, 1);
    ASSERT_EQ(one.channels, 1u);
    EXPECT_EQ(one.data<uint16_t>()[0], floatToHalf(0.1f));
    ImageData bad = f;
    bad.bytes.pop_back();
    EXPECT_THROW(convert(bad, PixelType::U8, ColorSpace::SRGB), Error);
}
