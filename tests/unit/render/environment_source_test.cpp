// Decoding the environment: crosses cut into the right faces (with the vertical cross's +z
// turned), and one InputError line naming the file for each bad image.
#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "engine/render/environment_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <unistd.h>

namespace texel {
namespace {

class EnvironmentSourceTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("texel-envsrc-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    // An 8-bit image whose texel (x, y) has red x, green y, blue `tag`.
    std::filesystem::path write(const std::string& name, uint32_t w, uint32_t h, uint8_t tag = 0) {
        ImageData img = ImageData::make(w, h, 4, PixelType::U8, ColorSpace::SRGB);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                uint8_t* p = img.data<uint8_t>() + (size_t(y) * w + x) * 4;
                p[0] = uint8_t(x), p[1] = uint8_t(y), p[2] = tag, p[3] = 255;
            }
        saveImage(dir_ / name, img);
        return dir_ / name;
    }
    Environment faces(const std::vector<std::pair<uint32_t, uint32_t>>& sizes) {
        Environment env;
        env.source = Environment::Source::Faces;
        for (size_t f = 0; f < 6; ++f)
            env.faces[f] = write("f" + std::to_string(f) + ".png", sizes[f].first, sizes[f].second,
                                 uint8_t(f * 40));
        return env;
    }
    std::string errorOf(const Environment& env) {
        try {
            loadEnvironmentSource(env);
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
            return e.what();
        }
        ADD_FAILURE() << "expected InputError";
        return {};
    }
    std::filesystem::path dir_;
};

// The 8-bit value of channel c of texel (x, y) in layer `layer` (decoded back to sRGB bytes).
int texel(const EnvironmentSource& s, uint32_t layer, uint32_t x, uint32_t y, int c) {
    const float v =
        s.cubeLayers.data<float>()[((size_t(layer) * s.faceSize + y) * s.faceSize + x) * 4 + c];
    const float e = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
    return int(std::lround(e * 255));
}

TEST_F(EnvironmentSourceTest, SixFacesInLayerOrder) {
    Environment env = faces({{8, 8}, {8, 8}, {8, 8}, {8, 8}, {8, 8}, {8, 8}});
    const EnvironmentSource s = loadEnvironmentSource(env);
    ASSERT_EQ(s.kind, EnvironmentSource::Kind::Cube);
    EXPECT_EQ(s.faceSize, 8u);
    for (size_t f = 0; f < 6; ++f)
        EXPECT_EQ(texel(s, kCubeLayerOfFace[f], 3, 5, 2), int(f * 40)) << f;
    EXPECT_EQ(texel(s, 0, 3, 5, 0), 3);
    EXPECT_EQ(texel(s, 0, 3, 5, 1), 5);
}

TEST_F(EnvironmentSourceTest, FaceTurnsAreClockwiseQuarters) {
    Environment env = faces({{8, 8}, {8, 8}, {8, 8}, {8, 8}, {8, 8}, {8, 8}});
    env.faceTurns[size_t(CubeFace::PosY)] = 1;
    env.faceTurns[size_t(CubeFace::NegY)] = 3;
    const EnvironmentSource s = loadEnvironmentSource(env);
    // Clockwise: the file's top-left texel (0, 0) lands top-right; new (x, y) = old (y, 7 - x).
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosY)], 1, 2, 0), 2);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosY)], 1, 2, 1), 6);
    // Anticlockwise: new (x, y) = old (7 - y, x).
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::NegY)], 1, 2, 0), 5);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::NegY)], 1, 2, 1), 1);
}

TEST_F(EnvironmentSourceTest, HorizontalCross) {
    Environment env;
    env.source = Environment::Source::File;
    env.file = write("h.png", 32, 24);
    const EnvironmentSource s = loadEnvironmentSource(env);
    ASSERT_EQ(s.kind, EnvironmentSource::Kind::Cube);
    ASSERT_EQ(s.faceSize, 8u);
    // +z is the fourth cell of the middle row: texel (1, 2) of it is cross texel (25, 10).
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosZ)], 1, 2, 0), 25);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosZ)], 1, 2, 1), 10);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosY)], 1, 2, 0), 9);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::NegY)], 1, 2, 1), 18);
}

TEST_F(EnvironmentSourceTest, VerticalCrossTurnsPlusZ) {
    Environment env;
    env.source = Environment::Source::File;
    env.file = write("v.png", 24, 32);
    const EnvironmentSource s = loadEnvironmentSource(env);
    ASSERT_EQ(s.faceSize, 8u);
    // +z is the bottom cell, turned: its texel (1, 2) is cross texel (8 + 6, 24 + 5).
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosZ)], 1, 2, 0), 14);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::PosZ)], 1, 2, 1), 29);
    EXPECT_EQ(texel(s, kCubeLayerOfFace[size_t(CubeFace::NegX)], 1, 2, 1), 10);
}

TEST_F(EnvironmentSourceTest, LatLong) {
    Environment env;
    env.source = Environment::Source::File;
    env.file = write("ll.png", 32, 16);
    const EnvironmentSource s = loadEnvironmentSource(env);
    EXPECT_EQ(s.kind, EnvironmentSource::Kind::LatLong);
    EXPECT_EQ(s.latLong.width, 32u);
    EXPECT_EQ(s.faceSize, 8u);
}

TEST_F(EnvironmentSourceTest, FacesOfDifferentSizes) {
    const std::string e = errorOf(faces({{8, 8}, {8, 8}, {8, 8}, {16, 16}, {8, 8}, {8, 8}}));
    EXPECT_NE(e.find("f3.png: a cube face must have the size of the others (8x8"),
              std::string::npos)
        << e;
}

TEST_F(EnvironmentSourceTest, NonSquareFace) {
    const std::string e = errorOf(faces({{8, 8}, {8, 6}, {8, 8}, {8, 8}, {8, 8}, {8, 8}}));
    EXPECT_NE(e.find("f1.png: a cube face must be square; this one is 8x6"), std::string::npos)
        << e;
}

TEST_F(EnvironmentSourceTest, CrossOfWrongAspect) {
    Environment env;
    env.source = Environment::Source::File;
    env.file = write("odd.png", 30, 24);
    const std::string e = errorOf(env);
    EXPECT_NE(e.find("odd.png: an environment image must be"), std::string::npos) << e;
    EXPECT_NE(e.find("30x24"), std::string::npos) << e;
}

TEST_F(EnvironmentSourceTest, UnreadableFile) {
    Environment env;
    env.source = Environment::Source::File;
    env.file = dir_ / "broken.png";
    std::ofstream(env.file) << "not a png";
    const std::string e = errorOf(env);
    EXPECT_NE(e.find("broken.png"), std::string::npos) << e;
}

} // namespace
} // namespace texel
