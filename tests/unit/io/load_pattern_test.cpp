// engine/io/load_pattern.h's rule, file by file: with an alpha channel, alpha as stored and RGB
// the file's sRGB colour; without one, alpha = the first channel / 255 (data, not decoded), RGB
// white. The result is the GPU's RGBA8 (R8G8B8A8_SRGB: sampling decodes RGB, keeps alpha), so
// an 8-bit file's bytes come through unchanged, and a 16-bit one's are rounded to 8 bits.
#include "engine/io/load_pattern.h"
#include "engine/io/save_image.h"
#include "tests/unit/io/assets.h"

#include <gtest/gtest.h>

#include <array>

namespace texel {
namespace {

ImageData pixel(uint32_t channels, std::initializer_list<uint8_t> bytes) {
    ImageData img = ImageData::make(1, 1, channels, PixelType::U8, ColorSpace::SRGB);
    std::copy(bytes.begin(), bytes.end(), img.data<uint8_t>());
    return img;
}

std::array<int, 4> at(const ImageData& p) {
    const uint8_t* v = p.data<uint8_t>();
    return {v[0], v[1], v[2], v[3]};
}

TEST(LoadPattern, AlphaFromTheAlphaChannelOrFromGray) {
    test::ScratchDir dir;
    struct Case {
        const char* name;
        ImageData file;
        std::array<int, 4> expected;
    };
    const Case cases[] = {
        {"rgba", pixel(4, {128, 100, 30, 64}), {128, 100, 30, 64}},
        {"gray_alpha", pixel(2, {128, 64}), {128, 128, 128, 64}},
        {"gray", pixel(1, {128}), {255, 255, 255, 128}},
        {"rgb", pixel(3, {128, 10, 20}), {255, 255, 255, 128}},
    };
    for (const Case& c : cases) {
        const auto path = dir.path / (std::string(c.name) + ".png");
        saveImage(path, c.file);
        const ImageData p = loadPatternImage(path);
        ASSERT_EQ(p.channels, 4u) << c.name;
        EXPECT_EQ(p.type, PixelType::U8) << c.name;
        EXPECT_EQ(p.colorSpace, ColorSpace::SRGB) << c.name;
        EXPECT_EQ(at(p), c.expected) << c.name;
    }
}

// A float gray file (EXR, linear): alpha is its value clamped to [0, 1] and rounded to the
// nearest byte, as the GPU stores it.
TEST(LoadPattern, FloatGrayRoundsToTheNearestByte) {
    test::ScratchDir dir;
    ImageData img = ImageData::make(3, 1, 1, PixelType::F32, ColorSpace::Linear);
    img.data<float>()[0] = 0.25f; // 63.75 -> 64
    img.data<float>()[1] = 1.5f;  // clamped: 255
    img.data<float>()[2] = -1.0f; // clamped: 0
    const auto path = dir.path / "gray.exr";
    saveImage(path, img);
    const ImageData p = loadPatternImage(path);
    ASSERT_EQ(p.width, 3u);
    const uint8_t* v = p.data<uint8_t>();
    EXPECT_EQ(int(v[3]), 64);
    EXPECT_EQ(int(v[7]), 255);
    EXPECT_EQ(int(v[11]), 0);
    EXPECT_EQ(int(v[0]), 255) << "white";
}

} // namespace
} // namespace texel
