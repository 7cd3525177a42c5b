// `texel-render mip-layout`: Williams' layout and the pyramid from the GPU-generated chain, checked
// against a CPU box chain computed here (decode with the exact sRGB EOTF, 2x2 average in double,
// encode, round — each level from the previous stored level, like the GPU), and the bad-input
// contract (exit 2, one line on stderr, no output). Runs the real binary with --validate.
#include "engine/io/color.h"
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"

#include "tests/cli/tool_run.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using texel::ColorSpace;
using texel::ImageData;
using texel::PixelType;

using texel::test::ToolRun;

ToolRun mipLayout(const std::string& args) {
    return texel::test::runTexelRender("mip-layout " + args);
}

size_t lines(const std::string& s) {
    return texel::test::lineCount(s);
}

uint8_t at(const ImageData& img, uint32_t x, uint32_t y, uint32_t c) {
    return img.data<uint8_t>()[(size_t(y) * img.width + x) * img.channels + c];
}

// CPU box chain of a power-of-two RGBA8 sRGB image.
std::vector<ImageData> cpuChain(const ImageData& level0) {
    std::vector<ImageData> chain{level0};
    while (chain.back().width > 1 || chain.back().height > 1) {
        const ImageData& s = chain.back();
        const uint32_t w = std::max(1u, s.width / 2), h = std::max(1u, s.height / 2);
        ImageData d = ImageData::make(w, h, 4, PixelType::U8, ColorSpace::SRGB);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                for (uint32_t c = 0; c < 4; ++c) {
                    double sum = 0;
                    for (uint32_t j = 0; j < 2; ++j)
                        for (uint32_t i = 0; i < 2; ++i) {
                            const uint32_t sx = std::min(2 * x + i, s.width - 1),
                                           sy = std::min(2 * y + j, s.height - 1);
                            const double v = at(s, sx, sy, c) / 255.0;
                            sum += c < 3 ? texel::srgbToLinear(float(v)) : v;
                        }
                    double v = sum / 4;
                    if (c < 3) v = texel::linearToSrgb(float(v));
                    d.data<uint8_t>()[(size_t(y) * w + x) * 4 + c] =
                        uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
                }
        chain.push_back(std::move(d));
    }
    return chain;
}

class MipLayout : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("texel_miplayout_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        out = dir / "out.png";
    }
    void TearDown() override { fs::remove_all(dir); }

    fs::path randomPng(uint32_t w, uint32_t h) {
        ImageData img = ImageData::make(w, h, 4, PixelType::U8, ColorSpace::SRGB);
        std::mt19937 rng(11);
        for (std::byte& b : img.bytes)
            b = std::byte(rng());
        const fs::path p = dir / "in.png";
        texel::saveImage(p, img);
        return p;
    }
    void expectInputError(const std::string& args, const std::string& mention) {
        const ToolRun r = mipLayout(args + " -o " + out.string());
        std::printf("[ stderr   ] %s", r.stderrText.c_str());
        EXPECT_EQ(r.exitCode, 2) << r.stderrText;
        EXPECT_EQ(lines(r.stderrText), 1u) << r.stderrText;
        EXPECT_NE(r.stderrText.find(mention), std::string::npos) << "should name " << mention;
        EXPECT_FALSE(fs::exists(out));
        for (const auto& e : fs::directory_iterator(dir))
            EXPECT_EQ(e.path().filename().string().find("out"), std::string::npos) << e.path();
    }
    fs::path dir, out;
};

TEST_F(MipLayout, WilliamsQuadrantsHoldTheChainsChannels) {
    const fs::path in = randomPng(32, 16);
    const ToolRun r = mipLayout(in.string() + " --validate --levels " + (dir / "levels").string() +
                                " -o " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(texel::test::texelMessages(r.stderrText), "") << r.stderrText;
    const ImageData layout = texel::loadImage(out, {PixelType::U8, ColorSpace::SRGB});
    ASSERT_EQ(layout.width, 64u);
    ASSERT_EQ(layout.height, 33u); // 16 + 8 + 4 + 2 + 1 + 2x1: the 1x1 level's B below its R
    const auto cpu = cpuChain(texel::loadImage(in, {PixelType::U8, ColorSpace::SRGB}));
    ASSERT_EQ(cpu.size(), 6u); // 32x16 .. 1x1
    uint32_t ox = 0, oy = 0, worst = 0;
    for (size_t m = 0; m < cpu.size(); ++m) {
        char name[32];
        std::snprintf(name, sizeof name, "level_%02zu.png", m);
        const ImageData level =
            texel::loadImage(dir / "levels" / name, {PixelType::U8, ColorSpace::SRGB});
        const ImageData& ref = cpu[m];
        ASSERT_EQ(level.width, ref.width);
        ASSERT_EQ(level.height, ref.height);
        const uint32_t w = ref.width, h = ref.height;
        const uint32_t quadrant[3][2] = {{ox, oy}, {ox + w, oy}, {ox, oy + h}};
        for (uint32_t c = 0; c < 3; ++c)
            for (uint32_t y = 0; y < h; ++y)
                for (uint32_t x = 0; x < w; ++x) {
                    const uint32_t lx = quadrant[c][0] + x, ly = quadrant[c][1] + y;
                    // The quadrant is exactly the written level's channel c, shown in its colour...
                    ASSERT_EQ(at(layout, lx, ly, c), at(level, x, y, c)) << "level " << m;
                    for (uint32_t k = 0; k < 3; ++k)
                        if (k != c) {
                            ASSERT_EQ(at(layout, lx, ly, k), 0) << "level " << m;
                        }
                    // ...and that is the CPU chain's channel within 1 LSB.
                    const int d = int(at(layout, lx, ly, c)) - int(at(ref, x, y, c));
                    worst = std::max<uint32_t>(worst, uint32_t(std::abs(d)));
                }
        ox += w;
        oy += h;
    }
    std::printf("[ measured ] williams 32x16: max |GPU - CPU| %u LSB over all levels\n", worst);
    EXPECT_LE(worst, 1u);
}

TEST_F(MipLayout, PyramidPutsLevelsSideBySide) {
    const fs::path in = randomPng(16, 8);
    const ToolRun r = mipLayout(in.string() + " --style pyramid --validate --levels " +
                                (dir / "levels").string() + " -o " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const ImageData layout = texel::loadImage(out, {PixelType::U8, ColorSpace::SRGB});
    ASSERT_EQ(layout.width, 16u + 8 + 4 + 2 + 1);
    ASSERT_EQ(layout.height, 8u);
    uint32_t ox = 0;
    for (size_t m = 0; m < 5; ++m) {
        char name[32];
        std::snprintf(name, sizeof name, "level_%02zu.png", m);
        const ImageData level =
            texel::loadImage(dir / "levels" / name, {PixelType::U8, ColorSpace::SRGB});
        for (uint32_t y = 0; y < level.height; ++y)
            for (uint32_t x = 0; x < level.width; ++x)
                for (uint32_t c = 0; c < 4; ++c)
                    ASSERT_EQ(at(layout, ox + x, y, c), at(level, x, y, c)) << "level " << m;
        ox += level.width;
    }
}

TEST_F(MipLayout, MissingInput) {
    expectInputError((dir / "absent.png").string(), "absent.png");
}

TEST_F(MipLayout, CorruptInput) {
    const fs::path p = dir / "corrupt.png";
    std::ofstream(p, std::ios::binary)
        << std::string("\x89PNG\r\n\x1a\n", 8) << std::string(100, 'x');
    expectInputError(p.string(), "corrupt.png");
}

TEST_F(MipLayout, EmptyInput) {
    const fs::path p = dir / "empty.png";
    std::ofstream(p, std::ios::binary); // 0 bytes
    expectInputError(p.string(), "empty.png");
}

TEST_F(MipLayout, UnsupportedInputAndOutput) {
    const fs::path txt = dir / "notes.txt";
    std::ofstream(txt) << "not an image";
    expectInputError(txt.string(), "notes.txt");
    const fs::path in = randomPng(4, 4);
    const ToolRun r = mipLayout(in.string() + " -o " + (dir / "out.jpg").string());
    EXPECT_EQ(r.exitCode, 2) << r.stderrText;
    EXPECT_EQ(lines(r.stderrText), 1u) << r.stderrText;
    EXPECT_FALSE(fs::exists(dir / "out.jpg"));
}

TEST_F(MipLayout, BadStyleOrFilter) {
    const fs::path in = randomPng(4, 4);
    expectInputError(in.string() + " --style mosaic", "mosaic");
    expectInputError(in.string() + " --filter gauss", "gauss");
}

// The layout is an image within 16384 per side too, refused from the input's header before its
// texels are read: Williams' 2w x 2h for an input just over 8192 wide.
TEST_F(MipLayout, LayoutOverTheLimitIsRefusedUpFront) {
    const fs::path big = dir / "wide.png";
    texel::saveImage(big, ImageData::make(8193, 1, 4, PixelType::U8, ColorSpace::SRGB));
    expectInputError(big.string(), "would make a williams layout of about 16386x2");
    expectInputError(big.string() + " --style pyramid", "over texel's limit of 16384");
}

TEST_F(MipLayout, OverDeviceLimit) {
    const fs::path big = dir / "wide.png";
    texel::saveImage(big, ImageData::make(16385, 1, 4, PixelType::U8, ColorSpace::SRGB));
    expectInputError(big.string(), "16385x1 exceeds");
}

} // namespace
