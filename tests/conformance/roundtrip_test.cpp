// Upload -> readback round trips through render-graph transfer passes: what comes back must be
// bit-identical for 8-bit sRGB, 16-bit float and 32-bit float images (no conversion may
// happen on a copy), and odd sizes must not be padded or shifted.
#include "engine/render/upload.h"
#include "tests/harness/gpu_test.h"

#include <random>

namespace texel::test {
namespace {

class RoundTrip
    : public GpuTest,
      public ::testing::WithParamInterface<std::tuple<PixelType, ColorSpace, uint32_t>> {};

ImageData randomImage(uint32_t w, uint32_t h, uint32_t channels, PixelType type, ColorSpace cs) {
    ImageData img = ImageData::make(w, h, channels, type, cs);
    std::mt19937 rng(42);
    if (type == PixelType::F32) {
        std::uniform_real_distribution<float> d(-10.0f, 10.0f);
        for (size_t i = 0; i < img.byteSize() / 4; ++i)
            img.data<float>()[i] = d(rng);
    } else if (type == PixelType::F16) {
        // Any finite half: exponent field 0..30 (31 would be inf/NaN, which may be canonicalized).
        for (size_t i = 0; i < img.byteSize() / 2; ++i) {
            uint16_t bits = uint16_t(rng());
            if (((bits >> 10) & 31) == 31) bits &= ~uint16_t(1 << 14);
            img.data<uint16_t>()[i] = bits;
        }
    } else {
        for (std::byte& b : img.bytes)
            b = std::byte(rng());
    }
    return img;
}

std::string formatName(const ::testing::TestParamInfo<RoundTrip::ParamType>& info) {
    const PixelType type = std::get<0>(info.param);
    const char* t = type == PixelType::U8 ? "U8" : type == PixelType::F16 ? "F16" : "F32";
    return std::string(t) + (std::get<1>(info.param) == ColorSpace::SRGB ? "_sRGB_" : "_linear_") +
           std::to_string(std::get<2>(info.param)) + "ch";
}

TEST_P(RoundTrip, IsBitExact) {
    const auto [type, colorSpace, channels] = GetParam();
    const ImageData source = randomImage(37, 23, channels, type, colorSpace);
    ImageDesc desc;
    desc.format = vkFormatFor(source);
    desc.width = source.width;
    desc.height = source.height;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image image(allocator(), desc, "roundtrip");

    RenderGraph upload;
    Uploader uploader(allocator());
    uploader.uploadImage(upload, image, source);
    upload.run(ctx(), allocator(), {});

    // A second graph picks the image up in the state the first left it in.
    RenderGraph read;
    ImageHandle h =
        read.importImage("roundtrip", external(image), ImageState::after(Access::SampledFragment));
    Readback readback(allocator(), read, h, image.desc(), "roundtrip");
    read.run(ctx(), allocator(), {});
    const ImageData back = readback.result();

    ASSERT_EQ(back.width, source.width);
    ASSERT_EQ(back.height, source.height);
    ASSERT_EQ(back.channels, source.channels);
    ASSERT_EQ(back.type, source.type);
    size_t differing = 0;
    for (size_t i = 0; i < source.bytes.size(); ++i)
        differing += back.bytes[i] != source.bytes[i];
    std::printf("[ measured ] round trip %ux%u x%u: %zu of %zu bytes differ\n", source.width,
                source.height, channels, differing, source.bytes.size());
    EXPECT_EQ(differing, 0u);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(std::make_tuple(PixelType::U8, ColorSpace::SRGB, 4u),
                                           std::make_tuple(PixelType::U8, ColorSpace::Linear, 1u),
                                           std::make_tuple(PixelType::F16, ColorSpace::Linear, 4u),
                                           std::make_tuple(PixelType::F32, ColorSpace::Linear, 4u),
                                           std::make_tuple(PixelType::F32, ColorSpace::Linear, 1u)),
                         formatName);

} // namespace
} // namespace texel::test
