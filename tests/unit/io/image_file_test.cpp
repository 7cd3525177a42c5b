#include "assets.h"

#include "engine/core/error.h"
#include "engine/io/color.h"
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>

using namespace texel;
namespace fs = std::filesystem;

namespace {

// Random content so a round trip that loses or reorders anything is caught.
ImageData randomImage(uint32_t w, uint32_t h, uint32_t c, PixelType t, ColorSpace cs,
                      uint32_t seed) {
    ImageData img = ImageData::make(w, h, c, t, cs);
    std::mt19937 rng(seed);
    size_t n = static_cast<size_t>(w) * h * c;
    for (size_t i = 0; i < n; ++i) {
        switch (t) {
        case PixelType::U8:
            img.data<uint8_t>()[i] = static_cast<uint8_t>(rng() & 0xff);
            break;
        case PixelType::F16:
            img.data<uint16_t>()[i] =
                floatToHalf(std::uniform_real_distribution<float>(-4.0f, 40.0f)(rng));
            break;
        case PixelType::F32:
            img.data<float>()[i] = std::uniform_real_distribution<float>(-4.0f, 40.0f)(rng);
            break;
        }
    }
    return img;
}

std::vector<fs::path> listFolder(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        out.push_back(e.path().filename());
    return out;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError thrown)";
}

} // namespace

class IoTestRoundTrip : public ::testing::TestWithParam<uint32_t> {};

TEST_P(IoTestRoundTrip, PngU8IsExact) {
    test::ScratchDir dir;
    uint32_t c = GetParam();
    ImageData img = randomImage(37, 19, c, PixelType::U8, ColorSpace::SRGB, 1 + c);
    saveImage(dir.path / "a.png", img);
    ImageData back = loadImage(dir.path / "a.png", {PixelType::U8, ColorSpace::SRGB});
    EXPECT_EQ(back.width, 37u);
    EXPECT_EQ(back.height, 19u);
    EXPECT_EQ(back.channels, c);
    EXPECT_EQ(back.colorSpace, ColorSpace::SRGB);
    EXPECT_TRUE(back.bytes == img.bytes);
}

TEST_P(IoTestRoundTrip, ExrF32IsExact) {
    test::ScratchDir dir;
    uint32_t c = GetParam();
    ImageData img = randomImage(23, 11, c, PixelType::F32, ColorSpace::Linear, 10 + c);
    saveImage(dir.path / "a.exr", img);
    ImageData back = loadImage(dir.path / "a.exr", {PixelType::F32, ColorSpace::Linear});
    EXPECT_EQ(back.channels, c);
    EXPECT_EQ(back.type, PixelType::F32);
    EXPECT_TRUE(back.bytes == img.bytes);
}

TEST_P(IoTestRoundTrip, ExrF16IsExact) {
    test::ScratchDir dir;
    uint32_t c = GetParam();
    ImageData img = randomImage(23, 11, c, PixelType::F16, ColorSpace::Linear, 20 + c);
    saveImage(dir.path / "a.exr", img);
    ImageData back = loadImage(dir.path / "a.exr", {PixelType::F16, ColorSpace::Linear});
    EXPECT_EQ(back.channels, c);
    EXPECT_TRUE(back.bytes == img.bytes);
}

INSTANTIATE_TEST_SUITE_P(Channels, IoTestRoundTrip, ::testing::Values(1u, 2u, 3u, 4u));

TEST(IoTestLoad, SrgbPngAsFloatIsLinearizedAndLinearPngIsNot) {
    test::ScratchDir dir;
    ImageData img = ImageData::make(2, 1, 1, PixelType::U8, ColorSpace::SRGB);
    img.data<uint8_t>()[0] = 128;
    img.data<uint8_t>()[1] = 255;
    saveImage(dir.path / "g.png", img);
    ImageData color = loadImage(dir.path / "g.png", {PixelType::F32, ColorSpace::SRGB});
    EXPECT_EQ(color.colorSpace, ColorSpace::Linear);
    EXPECT_NEAR(color.data<float>()[0], 0.2158605f, 1e-6f);
    EXPECT_EQ(color.data<float>()[1], 1.0f);
    ImageData data = loadImage(dir.path / "g.png", {PixelType::F32, ColorSpace::Linear});
    EXPECT_FLOAT_EQ(data.data<float>()[0], 128 / 255.0f);
    // Override: a color-map request on a file known to hold raw data.
    LoadOptions o{PixelType::F32, ColorSpace::SRGB};
    o.fileIsSRGB = false;
    EXPECT_FLOAT_EQ(loadImage(dir.path / "g.png", o).data<float>()[0], 128 / 255.0f);
}

TEST(IoTestLoad, GrayPngExpandsToRgba) {
    test::ScratchDir dir;
    ImageData img = randomImage(5, 3, 1, PixelType::U8, ColorSpace::Linear, 7);
    saveImage(dir.path / "g.png", img);
    LoadOptions o{PixelType::U8, ColorSpace::Linear};
    o.channels = 4;
    ImageData rgba = loadImage(dir.path / "g.png", o);
    ASSERT_EQ(rgba.channels, 4u);
    for (size_t i = 0; i < 15; ++i) {
        uint8_t g = img.data<uint8_t>()[i];
        const uint8_t* p = rgba.data<uint8_t>() + i * 4;
        ASSERT_EQ(p[0], g);
        ASSERT_EQ(p[1], g);
        ASSERT_EQ(p[2], g);
        ASSERT_EQ(p[3], 255);
    }
}

TEST(IoTestSave, FloatToPngIsSrgbEncodedOnlyWhenLabelledSrgb) {
    test::ScratchDir dir;
    ImageData f = ImageData::make(1, 1, 3, PixelType::F32, ColorSpace::SRGB);
    float v[3] = {0.2158605f, 1.5f, -1.0f};
    std::memcpy(f.bytes.data(), v, sizeof v);
    saveImage(dir.path / "s.png", f);
    ImageData s = loadImage(dir.path / "s.png", {PixelType::U8, ColorSpace::SRGB});
    EXPECT_EQ(s.data<uint8_t>()[0], 128);
    EXPECT_EQ(s.data<uint8_t>()[1], 255);
    EXPECT_EQ(s.data<uint8_t>()[2], 0);
    f.colorSpace = ColorSpace::Linear;
    saveImage(dir.path / "l.png", f);
    EXPECT_EQ(loadImage(dir.path / "l.png", {PixelType::U8, ColorSpace::Linear}).data<uint8_t>()[0],
              55);
}

TEST(IoTestSave, CreatesMissingParentAndOverwrites) {
    test::ScratchDir dir;
    fs::path p = dir.path / "sub" / "deeper" / "x.png";
    saveImage(p, randomImage(4, 4, 3, PixelType::U8, ColorSpace::SRGB, 1));
    ImageData second = randomImage(4, 4, 3, PixelType::U8, ColorSpace::SRGB, 2);
    saveImage(p, second);
    EXPECT_TRUE(loadImage(p).bytes == second.bytes);
    EXPECT_EQ(listFolder(p.parent_path()).size(), 1u); // no temporary left behind
}

TEST(IoTestErrors, MissingFile) {
    test::ScratchDir dir;
    std::string msg = messageOf([&] { loadImage(dir.path / "nope.png"); });
    EXPECT_NE(msg.find("nope.png"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

TEST(IoTestErrors, TruncatedPngIsAnInputErrorNamingTheFile) {
    test::ScratchDir dir;
    saveImage(dir.path / "full.png", randomImage(64, 64, 3, PixelType::U8, ColorSpace::SRGB, 3));
    std::ifstream in(dir.path / "full.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 200u);
    std::ofstream(dir.path / "cut.png", std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    std::string msg = messageOf([&] { loadImage(dir.path / "cut.png"); });
    EXPECT_NE(msg.find("cut.png"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(IoTestErrors, GarbagePngIsAnInputError) {
    test::ScratchDir dir;
    std::ofstream(dir.path / "junk.png") << "this is not a png file at all";
    std::string msg = messageOf([&] { loadImage(dir.path / "junk.png"); });
    EXPECT_NE(msg.find("junk.png"), std::string::npos) << msg;
}

// Only the extension's reader is tried (OpenImageIO would try all of its others, LibRaw's
// among them): a PNG named .jpg is an input error saying what the file holds, and a file of no
// supported format keeps the reader's own message.
TEST(IoTestErrors, ContentsOfAnotherFormatThanTheExtensionSays) {
    test::ScratchDir dir;
    saveImage(dir.path / "a.png", randomImage(4, 4, 3, PixelType::U8, ColorSpace::SRGB, 4));
    fs::copy_file(dir.path / "a.png", dir.path / "a.jpg");
    std::string msg = messageOf([&] { loadImage(dir.path / "a.jpg"); });
    EXPECT_NE(msg.find("a.jpg: its contents are PNG, but its extension '.jpg' says JPEG: "
                       "rename it to .png"),
              std::string::npos)
        << msg;
    saveImage(dir.path / "b.exr", randomImage(4, 4, 3, PixelType::F32, ColorSpace::Linear, 4));
    fs::copy_file(dir.path / "b.exr", dir.path / "b.tif");
    msg = messageOf([&] { loadImage(dir.path / "b.tif"); });
    EXPECT_NE(msg.find("b.tif: its contents are OpenEXR, but"), std::string::npos) << msg;
    std::ofstream(dir.path / "c.bmp") << "GIF89a, not a BMP";
    msg = messageOf([&] { loadImage(dir.path / "c.bmp"); });
    EXPECT_NE(msg.find("c.bmp: unreadable or corrupt image"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(IoTestErrors, UnsupportedFormatAndUnknownSaveExtension) {
    test::ScratchDir dir;
    std::ofstream(dir.path / "a.xyz") << "data";
    std::string msg = messageOf([&] { loadImage(dir.path / "a.xyz"); });
    EXPECT_NE(msg.find("a.xyz"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unsupported"), std::string::npos) << msg;
    msg = messageOf([&] {
        saveImage(dir.path / "out.webp", randomImage(2, 2, 3, PixelType::U8, ColorSpace::SRGB, 1));
    });
    EXPECT_NE(msg.find("out.webp"), std::string::npos) << msg;
    EXPECT_TRUE(listFolder(dir.path).size() == 1u); // only a.xyz
}

TEST(IoTestErrors, ZeroSizeSaveIsAnInputError) {
    test::ScratchDir dir;
    ImageData empty = ImageData::make(0, 4, 3, PixelType::U8, ColorSpace::SRGB);
    EXPECT_THROW(saveImage(dir.path / "e.png", empty), InputError);
    EXPECT_TRUE(listFolder(dir.path).empty());
}

TEST(IoTestErrors, FailedSaveLeavesNoTemporaryFile) {
    test::ScratchDir dir;
    // The target is a non-empty folder: writing the temporary works, the final rename fails.
    fs::create_directories(dir.path / "out.png" / "keep");
    EXPECT_THROW(
        saveImage(dir.path / "out.png", randomImage(8, 8, 4, PixelType::U8, ColorSpace::SRGB, 5)),
        Error);
    auto entries = listFolder(dir.path);
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0], fs::path("out.png"));
    EXPECT_TRUE(fs::is_directory(dir.path / "out.png"));
}

// libjpeg fills a truncated JPEG with grey and reports success with a warning: the warning is
// corrupt input.
TEST(IoTestErrors, TruncatedJpegIsAnInputError) {
    test::ScratchDir dir;
    const ImageData img = randomImage(64, 64, 3, PixelType::U8, ColorSpace::SRGB, 9);
    auto out = OIIO::ImageOutput::create("jpeg");
    ASSERT_TRUE(out && out->open((dir.path / "full.jpg").string(),
                                 OIIO::ImageSpec(64, 64, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, img.bytes.data()) && out->close());
    EXPECT_EQ(loadImage(dir.path / "full.jpg").width, 64u);
    std::ifstream in(dir.path / "full.jpg", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir.path / "cut.jpg", std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 2 / 3));
    std::string msg = messageOf([&] { loadImage(dir.path / "cut.jpg"); });
    EXPECT_NE(msg.find("cut.jpg: corrupt or truncated image"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// NaN and infinite texels in float files are refused (not replaced): a render or a mip chain
// would spread them. The message names the file and the first such texel.
TEST(IoTestErrors, NonFiniteTexelsInFloatFilesAreRefused) {
    test::ScratchDir dir;
    for (const float bad : {std::nanf(""), INFINITY, -INFINITY}) {
        ImageData img = randomImage(8, 4, 3, PixelType::F32, ColorSpace::Linear, 2);
        img.data<float>()[(2 * 8 + 5) * 3 + 1] = bad;
        saveImage(dir.path / "bad.exr", img);
        std::string msg = messageOf([&] { loadImage(dir.path / "bad.exr", {PixelType::F32}); });
        EXPECT_NE(msg.find("bad.exr: texel (5, 2) is "), std::string::npos) << msg;
    }
}

// A header's size claim is bounded before any pixel memory is allocated.
TEST(IoTestErrors, HeaderDimensionsPastTheLimit) {
    test::ScratchDir dir;
    // A 54-byte BMP header claiming 20000 x 20000 24-bit pixels, with no pixels.
    std::string bmp(54, '\0');
    auto put32 = [&](size_t at, uint32_t v) {
        for (int k = 0; k < 4; ++k)
            bmp[at + k] = char((v >> (8 * k)) & 0xff);
    };
    bmp[0] = 'B', bmp[1] = 'M';
    put32(2, 54), put32(10, 54), put32(14, 40), put32(18, 20000), put32(22, 20000);
    bmp[26] = 1, bmp[28] = 24;
    std::ofstream(dir.path / "huge.bmp", std::ios::binary) << bmp;
    std::string msg = messageOf([&] { loadImage(dir.path / "huge.bmp"); });
    EXPECT_NE(msg.find("huge.bmp: 20000x20000 exceeds texel's limit of 16384"), std::string::npos)
        << msg;
}

TEST(IoTestErrors, MaxDimension) {
    test::ScratchDir dir;
    saveImage(dir.path / "wide.png", randomImage(40, 3, 1, PixelType::U8, ColorSpace::Linear, 1));
    LoadOptions o;
    o.maxDimension = 32;
    std::string msg = messageOf([&] { loadImage(dir.path / "wide.png", o); });
    EXPECT_NE(msg.find("wide.png: 40x3 exceeds the device limit of 32"), std::string::npos) << msg;
    o.maxDimension = 40;
    EXPECT_EQ(loadImage(dir.path / "wide.png", o).width, 40u);
}

TEST(IoTestAssets, CastellWallJpeg) {
    TEXEL_REQUIRE_ASSETS(assets);
    ImageData img = loadImage(assets / "castell_wall" / "castell_wall_gk_v01_cc.jpg");
    EXPECT_EQ(img.width, 1024u);
    EXPECT_EQ(img.height, 1024u);
    EXPECT_EQ(img.channels, 3u);
    EXPECT_EQ(img.type, PixelType::U8);
    EXPECT_EQ(img.colorSpace, ColorSpace::SRGB);
    // A real photo: not all one value.
    auto [lo, hi] = std::minmax_element(img.bytes.begin(), img.bytes.end());
    EXPECT_LT(std::to_integer<int>(*lo) + 50, std::to_integer<int>(*hi));
}

TEST(IoTestAssets, RockwallHeightBmpIsOneChannel) {
    TEXEL_REQUIRE_ASSETS(assets);
    ImageData img =
        loadImage(assets / "rockwall" / "rockwall_height.bmp", {PixelType::U8, ColorSpace::Linear});
    EXPECT_EQ(img.width, 256u);
    EXPECT_EQ(img.height, 256u);
    EXPECT_EQ(img.channels, 1u);
    EXPECT_EQ(img.colorSpace, ColorSpace::Linear);
    ImageData f = loadImage(assets / "rockwall" / "rockwall_height.bmp",
                            {PixelType::F32, ColorSpace::Linear});
    EXPECT_FLOAT_EQ(f.data<float>()[1000], std::to_integer<int>(img.bytes[1000]) / 255.0f);
}

TEST(IoTestAssets, CourtyardExrDwabIsFloatHdr) {
    TEXEL_REQUIRE_ASSETS(assets);
    ImageData img =
        loadImage(assets / "equirect" / "courtyard.exr", {PixelType::F32, ColorSpace::Linear});
    EXPECT_EQ(img.width, 1024u);
    EXPECT_EQ(img.height, 512u);
    EXPECT_EQ(img.channels, 3u);
    EXPECT_EQ(img.type, PixelType::F32);
    float maxV = 0.0f;
    double sumR = 0.0;
    size_t n = static_cast<size_t>(img.width) * img.height;
    for (size_t i = 0; i < n * 3; ++i) {
        float v = img.data<float>()[i];
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GT(v, -0.01f); // DWAB is lossy: values a little below 0 do occur (min -0.0032)
        maxV = std::max(maxV, v);
        if (i % 3 == 0) sumR += v;
    }
    // oiiotool --printstats: max 55.56, mean red 0.6373.
    EXPECT_NEAR(sumR / n, 0.6373, 0.002);
    EXPECT_NEAR(maxV, 55.5625f, 0.01f); // high dynamic range survived (not clamped)
}
