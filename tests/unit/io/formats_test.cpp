// Formats the round-trip tests do not cover: 16-bit TIFF, Radiance HDR, gray PNG asset.
#include "assets.h"

#include "engine/io/color.h"
#include "engine/io/load_image.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>

using namespace texel;

TEST(IoTestFormats, Tiff16BitColorMapIsLinearizedAsFloatAndRequantizedAsU8) {
    test::ScratchDir dir;
    std::string path = (dir.path / "t.tif").string();
    const uint16_t px[3] = {0, 32896, 65535}; // 32896 / 65535 = 128 / 255
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(3, 1, 1, OIIO::TypeDesc::UINT16);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px));
    out->close();

    ImageData f = loadImage(path, {PixelType::F32, ColorSpace::SRGB});
    EXPECT_NEAR(f.data<float>()[1], srgbToLinear(128.0f / 255.0f), 1e-6f);
    EXPECT_EQ(f.data<float>()[2], 1.0f);
    ImageData u = loadImage(path, {PixelType::U8, ColorSpace::SRGB});
    EXPECT_EQ(u.data<uint8_t>()[1], 128); // decoded then re-encoded: same value back
    ImageData raw = loadImage(path, {PixelType::F32, ColorSpace::Linear});
    EXPECT_NEAR(raw.data<float>()[1], 32896.0f / 65535.0f, 1e-6f);
}

TEST(IoTestFormats, RadianceHdrIsLinearFloat) {
    test::ScratchDir dir;
    // Two flat (non run-length encoded) RGBE pixels: mantissa * 2^(exponent - 136).
    std::ofstream f(dir.path / "a.hdr", std::ios::binary);
    f << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
    const unsigned char rgbe[8] = {128, 64, 32, 129, 128, 128, 128, 136};
    f.write(reinterpret_cast<const char*>(rgbe), 8);
    f.close();
    ImageData img = loadImage(dir.path / "a.hdr", {PixelType::F32, ColorSpace::SRGB});
    ASSERT_EQ(img.width, 2u);
    ASSERT_EQ(img.channels, 3u);
    EXPECT_EQ(img.colorSpace, ColorSpace::Linear);
    const float* p = img.data<float>();
    // Not sRGB-decoded even though a color map was asked for: float files are linear.
    EXPECT_NEAR(p[0], 1.0f, 0.01f);
    EXPECT_NEAR(p[1], 0.5f, 0.01f);
    EXPECT_NEAR(p[2], 0.25f, 0.01f);
    EXPECT_NEAR(p[3], 128.0f, 1.0f); // HDR: far above 1
}

TEST(IoTestAssets, NoisePngGrayExpandsToRgb) {
    TEXEL_REQUIRE_ASSETS(assets);
    LoadOptions o{PixelType::U8, ColorSpace::Linear};
    ImageData gray = loadImage(assets / "noise" / "noise_128.png", o);
    EXPECT_EQ(gray.width, 128u);
    EXPECT_EQ(gray.channels, 1u);
    o.channels = 3;
    ImageData rgb = loadImage(assets / "noise" / "noise_128.png", o);
    ASSERT_EQ(rgb.channels, 3u);
    for (size_t i = 0; i < 128 * 128; i += 97)
        ASSERT_EQ(rgb.bytes[i * 3 + 2], gray.bytes[i]);
}
