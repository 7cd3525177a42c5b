// engine/io/load_pattern.h's rule, file by file: with an alpha channel, alpha as stored and RGB
// sRGB-decoded; without one, alpha = the first channel / 255 (data, not decoded), RGB white;
// and the GPU form keeps both readings (RGB re-encoded to the same bytes, alpha unchanged).
#include "engine/io/color.h"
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

std::array<float, 4> at(const ImageData& p) {
    const float* v = p.data<float>();
    return {v[0], v[1], v[2], v[3]};
}

TEST(LoadPattern, AlphaFromTheAlphaChannelOrFromGray) {
    test::ScratchDir dir;
    const float decoded = srgbToLinear(128.0f / 255);
    struct Case {
        const char* name;
        ImageData file;
        std::array<float, 4> expected;
    };
    const Case cases[] = {
        {"rgba", pixel(4, {128, 128, 128, 64}), {decoded, decoded, decoded, 64.0f / 255}},
        {"gray_alpha", pixel(2, {128, 64}), {decoded, decoded, decoded, 64.0f / 255}},
        {"gray", pixel(1, {128}), {1, 1, 1, 128.0f / 255}},
        {"rgb", pixel(3, {128, 10, 20}), {1, 1, 1, 128.0f / 255}},
    };
    for (const Case& c : cases) {
        const auto path = dir.path / (std::string(c.name) + ".png");
        saveImage(path, c.file);
        const ImageData p = loadPatternImage(path);
        ASSERT_EQ(p.channels, 4u) << c.name;
        const std::array<float, 4> v = at(p);
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(v[k], c.expected[k], 1e-6) << c.name << " channel " << k;
        const ImageData gpu = patternTexture(p);
        EXPECT_EQ(gpu.colorSpace, ColorSpace::SRGB) << c.name;
        const uint8_t* b = gpu.data<uint8_t>();
        EXPECT_EQ(b[3], c.expected[3] == 64.0f / 255 ? 64 : 128) << c.name;
        EXPECT_EQ(b[0], c.expected[0] == 1 ? 255 : 128) << c.name;
    }
}

} // namespace
} // namespace texel
