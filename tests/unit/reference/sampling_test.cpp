#include "engine/core/error.h"
#include "engine/reference/mip_chain.h"
#include "engine/reference/sampling.h"

#include <gtest/gtest.h>

using namespace texel;

namespace {

// A w x h RGBA float image with texel (x, y) = (x, y, x + 10 y, 1): every texel is distinct.
ImageData ramp(uint32_t w, uint32_t h) {
    ImageData img = ImageData::make(w, h, 4, PixelType::F32, ColorSpace::Linear);
    glm::vec4* p = img.data<glm::vec4>();
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            p[y * w + x] = glm::vec4(float(x), float(y), float(x + 10 * y), 1.0f);
    return img;
}

// The value ramp() puts at texel (x, y).
glm::vec4 T(uint32_t x, uint32_t y) {
    return glm::vec4(float(x), float(y), float(x + 10 * y), 1.0f);
}

glm::vec2 centre(uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
    return {(x + 0.5f) / float(w), (y + 0.5f) / float(h)};
}

} // namespace

TEST(ReferenceSampling, WrapCoordinatesFollowTheVulkanFormulas) {
    // size 4: ... -5 -4 -3 -2 -1 | 0 1 2 3 | 4 5 6 7 8
    const int repeat[] = {3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0};
    const int clamp[] = {0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3};
    const int mirror[] = {3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0};
    for (int i = -5; i <= 8; ++i) {
        EXPECT_EQ(wrapCoordinate(i, 4, Wrap::Repeat), repeat[i + 5]) << i;
        EXPECT_EQ(wrapCoordinate(i, 4, Wrap::ClampToEdge), clamp[i + 5]) << i;
        EXPECT_EQ(wrapCoordinate(i, 4, Wrap::MirroredRepeat), mirror[i + 5]) << i;
    }
}

TEST(ReferenceSampling, BilinearAtTexelCentresIsExact) {
    ImageData img = ramp(5, 3);
    for (Wrap w : {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat})
        for (uint32_t y = 0; y < 3; ++y)
            for (uint32_t x = 0; x < 5; ++x) {
                EXPECT_EQ(sampleBilinear(img, centre(x, y, 5, 3), w), T(x, y));
                EXPECT_EQ(sampleNearest(img, centre(x, y, 5, 3), w), T(x, y));
            }
}

TEST(ReferenceSampling, BilinearHalfwayIsTheMean) {
    ImageData img = ramp(4, 4);
    glm::vec2 uvX((2.0f) / 4.0f, 1.5f / 4.0f); // between texels (1,1) and (2,1)
    EXPECT_EQ(sampleBilinear(img, uvX, Wrap::Repeat), 0.5f * (T(1, 1) + T(2, 1)));
    glm::vec2 uvXY(2.0f / 4.0f, 2.0f / 4.0f); // corner shared by (1,1) (2,1) (1,2) (2,2)
    EXPECT_EQ(sampleBilinear(img, uvXY, Wrap::Repeat),
              0.25f * (T(1, 1) + T(2, 1) + T(1, 2) + T(2, 2)));
    // A quarter of the way: weights 0.75 / 0.25.
    glm::vec2 uvQ(1.75f / 4.0f, 0.5f / 4.0f);
    glm::vec4 expect = 0.75f * T(1, 0) + 0.25f * T(2, 0);
    glm::vec4 got = sampleBilinear(img, uvQ, Wrap::Repeat);
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(got[c], expect[c], 1e-6f);
}

TEST(ReferenceSampling, EdgesDependOnTheWrapMode) {
    ImageData img = ramp(4, 4);
    glm::vec2 uv(0.0f, 0.5f / 4.0f); // left edge of row 0: halfway between columns -1 and 0
    EXPECT_EQ(sampleBilinear(img, uv, Wrap::Repeat), 0.5f * (T(3, 0) + T(0, 0)));
    EXPECT_EQ(sampleBilinear(img, uv, Wrap::ClampToEdge), T(0, 0));
    EXPECT_EQ(sampleBilinear(img, uv, Wrap::MirroredRepeat), T(0, 0));
    // u = 1 + 1/8 (half a texel past the right edge, at the centre of column 4).
    glm::vec2 past(1.0f + 0.5f / 4.0f, 0.5f / 4.0f);
    EXPECT_EQ(sampleBilinear(img, past, Wrap::Repeat), T(0, 0));
    EXPECT_EQ(sampleBilinear(img, past, Wrap::ClampToEdge), T(3, 0));
    EXPECT_EQ(sampleBilinear(img, past, Wrap::MirroredRepeat), T(3, 0));
    // Nearest uses floor(u * width): u exactly on a texel boundary takes the right texel.
    EXPECT_EQ(sampleNearest(img, {0.25f, 0.0f}, Wrap::Repeat), T(1, 0));
    EXPECT_EQ(sampleNearest(img, {-0.01f, 0.0f}, Wrap::Repeat), T(3, 0));
}

TEST(ReferenceSampling, MissingComponentsAndTypes) {
    ImageData g = ImageData::make(2, 1, 1, PixelType::U8, ColorSpace::Linear);
    g.data<uint8_t>()[0] = 0;
    g.data<uint8_t>()[1] = 255;
    EXPECT_EQ(sampleBilinear(g, {0.5f, 0.5f}, Wrap::ClampToEdge),
              glm::vec4(0.5f, 0.0f, 0.0f, 1.0f));
    g.colorSpace = ColorSpace::SRGB;
    EXPECT_THROW(sampleBilinear(g, {0.5f, 0.5f}), Error); // must be linearized first
}

TEST(ReferenceMips, LevelSizesFollowFloorHalving) {
    MipChain c = buildMipChain(ramp(7, 3));
    ASSERT_EQ(c.levelCount(), 3u);
    EXPECT_EQ(mipLevelCount(7, 3), 3u);
    EXPECT_EQ(mipLevelCount(1024, 512), 11u);
    EXPECT_EQ(c.levels[1].width, 3u);
    EXPECT_EQ(c.levels[1].height, 1u);
    EXPECT_EQ(c.levels[2].width, 1u);
    EXPECT_EQ(c.levels[2].height, 1u);
}

TEST(ReferenceMips, EvenSizesAverage2x2AndOddSizesUseAreaWeights) {
    // Even size: each level-1 texel is the plain mean of its 2x2 block.
    MipChain r = buildMipChain(ramp(4, 4));
    const glm::vec4* l1 = r.levels[1].data<glm::vec4>();
    EXPECT_EQ(l1[0], 0.25f * (T(0, 0) + T(1, 0) + T(0, 1) + T(1, 1)));
    EXPECT_EQ(l1[3], 0.25f * (T(2, 2) + T(3, 2) + T(2, 3) + T(3, 3)));
    // The last level is the mean of the whole image for any size (box filter preserves the mean).
    for (auto [w, h] : {std::pair{4u, 4u}, {5u, 3u}, {7u, 1u}, {9u, 6u}}) {
        ImageData img = ramp(w, h);
        MipChain c = buildMipChain(img);
        glm::vec4 mean(0.0f);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                mean += T(x, y);
        mean /= float(w * h);
        glm::vec4 last = c.levels.back().data<glm::vec4>()[0];
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(last[k], mean[k], 1e-5f) << w << "x" << h;
    }
    // 3 -> 1: the single texel covers all three with equal weights.
    ImageData three = ImageData::make(3, 1, 1, PixelType::F32, ColorSpace::Linear);
    three.data<float>()[0] = 0.0f;
    three.data<float>()[1] = 3.0f;
    three.data<float>()[2] = 9.0f;
    EXPECT_NEAR(buildMipChain(three).levels[1].data<float>()[0], 4.0f, 1e-6f);
    // 5 -> 2: texel 0 covers [0, 2.5): weights 0.4, 0.4, 0.2.
    ImageData five = ImageData::make(5, 1, 1, PixelType::F32, ColorSpace::Linear);
    for (int i = 0; i < 5; ++i)
        five.data<float>()[i] = float(i * i);
    MipChain f = buildMipChain(five);
    EXPECT_NEAR(f.levels[1].data<float>()[0], 0.4f * 0 + 0.4f * 1 + 0.2f * 4, 1e-6f);
    EXPECT_NEAR(f.levels[1].data<float>()[1], 0.2f * 4 + 0.4f * 9 + 0.4f * 16, 1e-5f);
}

TEST(ReferenceMips, TrilinearBlendsLevels) {
    MipChain c = buildMipChain(ramp(8, 8));
    glm::vec2 uv = centre(2, 3, 8, 8);
    EXPECT_EQ(sampleTrilinear(c, uv, 0.0f), T(2, 3));
    glm::vec4 l1 = sampleBilinear(c.levels[1], uv), l2 = sampleBilinear(c.levels[2], uv);
    glm::vec4 t = sampleTrilinear(c, uv, 1.25f);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(t[k], 0.75f * l1[k] + 0.25f * l2[k], 1e-5f);
    // Beyond the last level: the 1x1 level, which is the image mean.
    glm::vec4 top = c.levels[3].data<glm::vec4>()[0];
    EXPECT_EQ(sampleTrilinear(c, uv, 100.0f), top);
    EXPECT_EQ(sampleTrilinear(c, uv, -3.0f), T(2, 3));
}
