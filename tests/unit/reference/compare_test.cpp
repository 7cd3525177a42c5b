#include "engine/core/error.h"
#include "engine/reference/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace texel;

namespace {
ImageData grayF32(uint32_t w, uint32_t h, float v) {
    ImageData img = ImageData::make(w, h, 1, PixelType::F32, ColorSpace::Linear);
    for (uint32_t i = 0; i < w * h; ++i)
        img.data<float>()[i] = v;
    return img;
}
} // namespace

TEST(ReferenceCompare, IdenticalImagesHaveInfinitePsnr) {
    ImageData a = grayF32(8, 8, 0.3f);
    ImageDiff d = compareImages(a, a, 0.0);
    EXPECT_EQ(d.maxAbs, 0.0);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_TRUE(std::isinf(d.psnr) && d.psnr > 0);
    EXPECT_EQ(d.fractionOver, 0.0);
    EXPECT_EQ(d.pixelsCompared, 64u);
    std::string s = describe(d);
    EXPECT_NE(s.find("inf"), std::string::npos) << s;
    EXPECT_EQ(s.find('\n'), std::string::npos) << s;
}

TEST(ReferenceCompare, KnownDifferences) {
    ImageData a = grayF32(4, 4, 0.5f), b = a;
    b.data<float>()[4 * 2 + 3] = 0.6f; // (3, 2)
    b.data<float>()[1] = 0.52f;        // (1, 0)
    ImageDiff d = compareImages(a, b, 0.05);
    EXPECT_NEAR(d.maxAbs, 0.1, 1e-6);
    EXPECT_EQ(d.worstX, 3u);
    EXPECT_EQ(d.worstY, 2u);
    double rmse = std::sqrt((0.1 * 0.1 + 0.02 * 0.02) / 16.0);
    EXPECT_NEAR(d.rmse, rmse, 1e-6);
    EXPECT_NEAR(d.psnr, 20.0 * std::log10(1.0 / rmse), 1e-4);
    EXPECT_DOUBLE_EQ(d.fractionOver, 1.0 / 16.0);
    EXPECT_NE(describe(d).find("(3, 2)"), std::string::npos) << describe(d);
}

TEST(ReferenceCompare, U8ReadsAsValueOver255AndTypesMayDiffer) {
    ImageData a = ImageData::make(1, 1, 1, PixelType::U8, ColorSpace::SRGB);
    a.data<uint8_t>()[0] = 51; // 0.2, compared as stored (no sRGB decoding)
    ImageData b = grayF32(1, 1, 0.25f);
    EXPECT_NEAR(compareImages(a, b, 0.01).maxAbs, 0.05, 1e-6);
}

TEST(ReferenceCompare, MaskExcludesPixels) {
    ImageData a = grayF32(2, 1, 0.0f), b = a;
    b.data<float>()[1] = 1.0f;
    ImageData mask = grayF32(2, 1, 1.0f);
    mask.data<float>()[1] = 0.0f;
    ImageDiff d = compareImages(a, b, 0.0, &mask);
    EXPECT_EQ(d.maxAbs, 0.0);
    EXPECT_EQ(d.pixelsCompared, 1u);
    EXPECT_EQ(compareImages(a, b, 0.0).maxAbs, 1.0);
}

TEST(ReferenceCompare, NaNOnOneSideIsAnInfiniteDifference) {
    ImageData a = grayF32(2, 1, 0.0f), b = a;
    b.data<float>()[0] = std::numeric_limits<float>::quiet_NaN();
    ImageDiff d = compareImages(a, b, 0.5);
    EXPECT_TRUE(std::isinf(d.maxAbs));
    EXPECT_EQ(d.fractionOver, 0.5);
    EXPECT_LT(d.psnr, 0.0);
}

TEST(ReferenceCompare, ShapeMismatchIsAnError) {
    EXPECT_THROW(compareImages(grayF32(2, 2, 0), grayF32(2, 3, 0), 0.0), Error);
    ImageData rgb = ImageData::make(2, 2, 3, PixelType::F32, ColorSpace::Linear);
    EXPECT_THROW(compareImages(grayF32(2, 2, 0), rgb, 0.0), Error);
}

TEST(ReferenceCompare, DifferenceImageScalesAndClamps) {
    ImageData a = ImageData::make(2, 1, 4, PixelType::F32, ColorSpace::Linear), b = a;
    float* pb = b.data<float>();
    pb[0] = 0.1f;     // red of pixel 0 differs by 0.1
    pb[4 + 3] = 0.5f; // alpha of pixel 1 differs by 0.5
    ImageData d = differenceImage(a, b, 4.0);
    ASSERT_EQ(d.channels, 3u);
    ASSERT_EQ(d.type, PixelType::U8);
    const uint8_t* p = d.data<uint8_t>();
    EXPECT_EQ(p[0], 102); // 0.4 * 255
    EXPECT_EQ(p[1], 0);
    EXPECT_EQ(p[3], 255); // alpha 0.5 * 4 clamps, shown in all three
    EXPECT_EQ(p[5], 255);
}
