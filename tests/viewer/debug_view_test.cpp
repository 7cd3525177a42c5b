// texel-view's debug view of graph images other than the window-sized ones, driven by --script
// ("view ...") in a real X window (Xvfb) on lavapipe, validation on, each shown image against a
// CPU expectation that does not read the GPU's result:
// - a texture's mip level 1 against engine/reference's stored box chain (buildStoredMipChain),
// - its SAT, normalized, against a CPU summed-area table (satDouble) of the decoded texture,
// - a shadow map's depth where known points of the scene project (the light's world-to-clip
//   matrix as the viewer printed it; the plane y = 0 and the top of a sphere).
// The debug view shows stored values: a pixel's byte is round(255 v), and an image smaller than
// the window is magnified by a whole factor from the top left (debug_view_pass.h).
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/reference/mapping_textures.h"
#include "engine/reference/mip_chain.h"
#include "engine/reference/sat.h"
#include "tests/viewer/window_run.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace texel::test;

constexpr uint32_t kWidth = 160, kHeight = 120; // the window

// A 64x48 RGBA texture with ramps and noise (its mip levels and SAT are not trivial).
texel::ImageData testTexture() {
    texel::ImageData img =
        texel::ImageData::make(64, 48, 4, texel::PixelType::U8, texel::ColorSpace::SRGB);
    uint32_t seed = 12345;
    for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
            uint8_t* p = img.data<uint8_t>() + (size_t(y) * img.width + x) * 4;
            seed = seed * 1664525u + 1013904223u;
            p[0] = uint8_t((x * 4 + y * 2) % 256), p[1] = uint8_t(y * 5),
            p[2] = uint8_t(seed >> 24);
            p[3] = 255;
        }
    return img;
}

// The shown pixel of texel (i, j) of a w x h image: the centre of its square (scale as the
// shader computes it: a whole factor when the image is smaller than the window).
const uint8_t* shownTexel(const texel::ImageData& shot, uint32_t w, uint32_t h, double i,
                          double j) {
    double s = std::min(double(kWidth) / w, double(kHeight) / h);
    if (s >= 1) s = std::floor(s);
    const uint32_t x = uint32_t((i + 0.5) * s), y = uint32_t((j + 0.5) * s);
    return shot.data<uint8_t>() + (size_t(y) * shot.width + x) * 4;
}

TEST(ViewerDebugView, AMipLevelASatAndAShadowMapShowTheirCpuExpectations) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("debugview");
    const texel::ImageData texture = testTexture();
    texel::saveImage(dir / "tex.png", texture);
    std::ofstream(dir / "scene.toml")
        << "name = \"debug\"\n[camera]\nposition = [0.0, 3.0, 3.0]\ntarget = [0.0, 0.0, 0.0]\n"
           "[[light]]\ndirection = [0.0, -1.0, 0.0]\nshadow = true\nshadow_map_size = 64\n"
           "shadow_slope_bias = 0\nshadow_constant_bias = 0\n"
           "[[mesh]]\nshape = \"plane\"\nscale = [3.0, 3.0, 3.0]\n[mesh.material]\n"
           "texture = \"tex.png\"\nfilter = \"sat\"\n"
           "[[mesh]]\nshape = \"sphere\"\ntranslate = [0.0, 1.0, 0.0]\nscale = [0.5, 0.5, 0.5]\n";
    const fs::path mip = dir / "mip1.png", sat = dir / "sat.png", shadow = dir / "shadow.png";
    std::ofstream(dir / "script.txt")
        << "1 view image 0 texture 1\n2 screenshot " << mip.string()
        << "\n3 view sat 0\n4 screenshot " << sat.string() << "\n5 view shadow 0\n6 screenshot "
        << shadow.string() << "\n";
    ASSERT_EQ(runInWindow(dir, " " + (dir / "scene.toml").string() +
                                   " --width 160 --height 120 --no-panel --validate --frames 8 "
                                   "--script " +
                                   (dir / "script.txt").string()),
              0)
        << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");

    // Mip level 1 (32x24, shown 5x): the GPU chain against the CPU's, byte for byte within 1.
    const std::vector<texel::ImageData> chain =
        texel::buildStoredMipChain(texture, texel::MipReduce::Box);
    const texel::ImageData shotMip = texel::loadImage(mip), level = chain[1];
    int mipMax = 0;
    for (uint32_t j = 0; j < level.height; ++j)
        for (uint32_t i = 0; i < level.width; ++i)
            for (int c = 0; c < 3; ++c)
                mipMax = std::max(
                    mipMax, std::abs(int(shownTexel(shotMip, level.width, level.height, i, j)[c]) -
                                     int(level.data<uint8_t>()[(j * level.width + i) * 4 + c])));
    std::printf("[ measured ] mip level 1 (%ux%u) vs the reference chain: max %d/255\n",
                level.width, level.height, mipMax);
    EXPECT_LE(mipMax, 1);

    // The SAT over the decoded (linear) texels, normalized by the whole sum.
    texel::ImageData linear = texel::ImageData::make(
        texture.width, texture.height, 4, texel::PixelType::F32, texel::ColorSpace::Linear);
    for (size_t k = 0; k < size_t(texture.width) * texture.height * 4; ++k)
        linear.data<float>()[k] =
            k % 4 == 3 ? texture.data<uint8_t>()[k] / 255.0f
                       : float(texel::ref::srgbByteToLinear(texture.data<uint8_t>()[k]));
    const std::vector<double> table = texel::satDouble(linear);
    const texel::ImageData shotSat = texel::loadImage(sat);
    const size_t last = (size_t(texture.height) * texture.width - 1) * 4;
    double satMax = 0;
    for (uint32_t j = 0; j < texture.height; ++j)
        for (uint32_t i = 0; i < texture.width; ++i)
            for (int c = 0; c < 3; ++c) {
                const double expected =
                    table[(size_t(j) * texture.width + i) * 4 + c] / table[last + c];
                const double shown =
                    shownTexel(shotSat, texture.width, texture.height, i, j)[c] / 255.0;
                satMax = std::max(satMax, std::abs(shown - expected));
            }
    std::printf("[ measured ] SAT normalized (64x48) vs the CPU table: max %.4f (%.2f/255)\n",
                satMax, satMax * 255);
    EXPECT_LE(satMax, 1.0 / 255);

    // The shadow map (64x64, shown 1:1): depth where the plane and the sphere's top project.
    const size_t at = out.find("world to clip [");
    ASSERT_NE(at, std::string::npos) << out;
    std::istringstream numbers(out.substr(at + 15));
    glm::mat4 m;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            numbers >> m[col][row];
    const texel::ImageData shotShadow = texel::loadImage(shadow);
    double shadowMax = 0;
    for (const glm::vec3 p : {glm::vec3(2.0f, 0.0f, 2.0f), glm::vec3(-2.2f, 0.0f, 1.0f),
                              glm::vec3(1.0f, 0.0f, -2.5f), glm::vec3(0.0f, 1.5f, 0.0f)}) {
        const glm::vec4 clip = m * glm::vec4(p, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        const double u = (ndc.x + 1) / 2 * 64, v = (ndc.y + 1) / 2 * 64;
        const double shown =
            shownTexel(shotShadow, 64, 64, std::floor(u), std::floor(v))[0] / 255.0;
        std::printf(
            "[ measured ] shadow map at (%.1f, %.1f, %.1f): texel (%.1f, %.1f), depth %.4f, "
            "shown %.4f\n",
            p.x, p.y, p.z, u, v, ndc.z, shown);
        shadowMax = std::max(shadowMax, std::abs(shown - ndc.z));
    }
    EXPECT_LE(shadowMax, 1.5 / 255);
    fs::remove_all(dir);
}

} // namespace
