// finishDecodedImage: loadImage's path after the decoder, on images made in memory (the path
// the image fuzz target drives; cases it found are at the end).
#include "engine/core/error.h"
#include "engine/io/convert.h"
#include "engine/io/load_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace texel;

namespace {

ImageData floats(uint32_t w, uint32_t h, uint32_t c, std::initializer_list<float> values) {
    ImageData img = ImageData::make(w, h, c, PixelType::F32, ColorSpace::Linear);
    std::copy(values.begin(), values.end(), img.data<float>());
    return img;
}

} // namespace

TEST(DecodedImage, AsStoredComesBackUnchanged) {
    ImageData img = ImageData::make(3, 2, 4, PixelType::U8, ColorSpace::SRGB);
    for (size_t i = 0; i < img.bytes.size(); ++i)
        img.bytes[i] = std::byte(i * 7);
    const ImageData out = finishDecodedImage("x.png", img, {});
    EXPECT_EQ(out.bytes, img.bytes);
    EXPECT_EQ(out.colorSpace, ColorSpace::SRGB);
}

TEST(DecodedImage, NonFiniteTexelIsAnInputErrorNamingIt) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    try {
        finishDecodedImage("x.exr", floats(2, 1, 1, {0.5f, nan}), {PixelType::F32});
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "x.exr: texel (1, 0) is NaN: non-finite texels are not accepted");
    }
}

TEST(DecodedImage, GrayBecomesRgbaWithOpaqueAlpha) {
    const ImageData out =
        finishDecodedImage("x.exr", floats(1, 1, 1, {0.25f}), {PixelType::F32, {}, {}, 4});
    ASSERT_EQ(out.channels, 4u);
    EXPECT_EQ(out.data<float>()[0], 0.25f);
    EXPECT_EQ(out.data<float>()[2], 0.25f);
    EXPECT_EQ(out.data<float>()[3], 1.0f);
}

// Found by fuzz/image_fuzzer: a finite float texel beyond the half range (an HDR sun) loaded
// as F16 became infinite -- a texel the loader refuses when the file holds it.
TEST(DecodedImage, FuzzFloatBeyondTheHalfRangeSaturatesInF16) {
    const ImageData out =
        finishDecodedImage("x.exr", floats(3, 1, 1, {1e5f, -3e38f, 65504.0f}), {PixelType::F16});
    EXPECT_EQ(readLinear(out, 0, 0, 0), 65504.0f);
    EXPECT_EQ(readLinear(out, 1, 0, 0), -65504.0f);
    EXPECT_EQ(readLinear(out, 2, 0, 0), 65504.0f);
}
