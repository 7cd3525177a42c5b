// Normal mapping on the real castell_wall asset (../shared/assets; skipped without it): its
// colour, normal map (_nm) and height map (_hm). Which green convention the normal map uses is
// measured against its own height map, and then the normal technique must agree with the normal
// map it derives from that height map only when read with that convention.
#include "engine/io/color.h"
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class NormalAssets : public GpuTest {};

std::filesystem::path wall(const char* suffix) {
    return assetsDir() / "castell_wall" / (std::string("castell_wall_gk_v01_") + suffix + ".jpg");
}

// The normal map's red and green against the height map's slopes: the correlation of red with
// -dh/ds (s to the image's right) and of green with +dh/dt (t down the image). OpenGL maps
// (green up the image) have green ~ -dh/d(up) = +dh/dt: a positive green correlation; DirectX
// maps a negative one.
TEST_F(NormalAssets, CastellWallNormalMapGreenConvention) {
    TEXEL_REQUIRE_ASSETS();
    LoadOptions data;
    data.colorSpace = ColorSpace::Linear;
    data.fileIsSRGB = false;
    data.type = PixelType::F32;
    data.channels = 1;
    const ImageData h = loadImage(wall("hm"), data);
    data.channels = 4;
    const ImageData n = loadImage(wall("nm"), data);
    ASSERT_EQ(h.width, n.width);
    ASSERT_EQ(h.height, n.height);
    const uint32_t w = h.width, ht = h.height;
    auto height = [&](int x, int y) {
        return double(h.data<float>()[((y + ht) % ht) * w + (x + w) % w]);
    };
    double rs = 0, rr = 0, ss = 0, gt = 0, gg = 0, tt = 0;
    for (uint32_t y = 0; y < ht; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const double ds = (height(x + 1, y) - height(x - 1, y)) / 2.0;
            const double dt = (height(x, y + 1) - height(x, y - 1)) / 2.0;
            const float* p = n.data<float>() + (y * w + x) * 4;
            const double r = 2.0 * p[0] - 1.0, g = 2.0 * p[1] - 1.0;
            rs += r * -ds, rr += r * r, ss += ds * ds;
            gt += g * dt, gg += g * g, tt += dt * dt;
        }
    const double red = rs / std::sqrt(rr * ss), green = gt / std::sqrt(gg * tt);
    std::printf("[ measured ] castell_wall %ux%u: correlation of the normal map's red with "
                "-dh/ds %.3f, of its green with +dh/dt (t down the image) %.3f: %s convention\n",
                w, ht, red, green, green > 0 ? "opengl (green up)" : "directx (green down)");
    EXPECT_GT(red, 0.3); // red leans away from rising height, as documented
    // Measured -0.88: green points down the image as stored (directx; docs/scene.md).
    EXPECT_LT(green, -0.3);
}

std::string wallScene(const std::string& material, const std::string& view) {
    return R"(
technique = "normal"
[camera]
position = [0.0, 3.2, 2.4]
target = [0.0, 0.0, 0.0]
fov = 45
[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.3]
shadow = true
[[mesh]]
shape = "plane"
scale = [1.5, 1.0, 1.5]
[mesh.material]
texture = ")" +
           wall("cc").string() +
           R"("
height = ")" +
           wall("hm").string() +
           R"("
height_scale = 0.05
normal_view = ")" +
           view +
           R"("
)" + material +
           R"(
[output]
width = 192
height = 192
background = [0.0, 0.0, 0.0]
)";
}

ImageData render(Context& ctx, Allocator& allocator, const Scene& scene, bool hdr) {
    FrameRenderer renderer(ctx, allocator, scene);
    RenderRequest request;
    request.readHdr = hdr;
    RenderResult r = renderer.render(request);
    return hdr ? r.hdr : r.display;
}

glm::dvec3 normalAt(const ImageData& hdr, uint32_t i) {
    const uint16_t* p = hdr.data<uint16_t>() + i * 4;
    return 2.0 * glm::dvec3(halfToFloat(p[0]), halfToFloat(p[1]), halfToFloat(p[2])) - 1.0;
}

// Lit renders (validation-clean: the fixture fails on any message), and the given map's world
// normals against the ones derived from the height map: where both lean clearly along the
// plane's z (the bitangent), the signs agree with the measured green convention and disagree
// with the other one.
TEST_F(NormalAssets, CastellWallGivenMapAgreesWithDerivedOnlyInItsConvention) {
    TEXEL_REQUIRE_ASSETS();
    const std::string given = "normal_map = \"" + wall("nm").string() + "\"\n";
    for (const char* green : {"opengl", "directx"}) {
        const Scene lit = loadSceneText(
            wallScene(given + "normal_green = \"" + green + "\"", "lit"), "wall", testOutputDir());
        const ImageData image = render(ctx(), allocator(), lit, false);
        saveImage(testOutputDir() / (std::string("normal_castell_wall_") + green + ".png"), image);
    }
    const Scene derivedScene = loadSceneText(wallScene("", "normals"), "wall", testOutputDir());
    const ImageData derived = render(ctx(), allocator(), derivedScene, true);
    for (const char* green : {"opengl", "directx"}) {
        const Scene scene =
            loadSceneText(wallScene(given + "normal_green = \"" + green + "\"", "normals"), "wall",
                          testOutputDir());
        const ImageData mapped = render(ctx(), allocator(), scene, true);
        uint64_t both = 0, agreeZ = 0, agreeX = 0, bothX = 0;
        for (uint32_t i = 0; i < mapped.width * mapped.height; ++i) {
            const glm::dvec3 a = normalAt(mapped, i), b = normalAt(derived, i);
            if (glm::length(a) < 0.9 || glm::length(b) < 0.9) continue; // background
            if (std::abs(a.z) > 0.05 && std::abs(b.z) > 0.05) {
                ++both;
                if ((a.z > 0) == (b.z > 0)) ++agreeZ;
            }
            if (std::abs(a.x) > 0.05 && std::abs(b.x) > 0.05) {
                ++bothX;
                if ((a.x > 0) == (b.x > 0)) ++agreeX;
            }
        }
        const double z = double(agreeZ) / double(std::max<uint64_t>(both, 1));
        const double x = double(agreeX) / double(std::max<uint64_t>(bothX, 1));
        std::printf("[ measured ] castell_wall read as %s: the given map's normal leans the same "
                    "way as the derived one along B in %.1f%% of %llu pixels, along T in %.1f%% "
                    "of %llu\n",
                    green, 100 * z, (unsigned long long)both, 100 * x, (unsigned long long)bothX);
        EXPECT_GT(both, 1000u);
        EXPECT_GT(x, 0.9) << green;          // red is the same either way
        if (std::string(green) == "directx") // the convention measured above
            EXPECT_GT(z, 0.9);
        else
            EXPECT_LT(z, 0.5);
    }
}

// docs/scenes/normal-wall.toml (the README's picture: bump, derived and given normal map of
// castell_wall in one frame) renders validation-clean, at a quarter of its size.
TEST_F(NormalAssets, NormalWallSceneFileRenders) {
    TEXEL_REQUIRE_ASSETS();
    const Scene scene = loadScene((sourceDir() / "docs" / "scenes" / "normal-wall.toml").string(),
                                  {"output.width=240", "output.height=90"});
    ASSERT_EQ(scene.meshes.size(), 3u);
    const ImageData image = render(ctx(), allocator(), scene, false);
    saveImage(testOutputDir() / "normal_wall_scene.png", image);
    // Every panel shows: the middle row differs from the background (pixel 0, 0) across
    // most of each third.
    const uint8_t* background = image.data<uint8_t>();
    for (uint32_t third = 0; third < 3; ++third) {
        uint32_t wall = 0;
        for (uint32_t x = third * 80 + 20; x < third * 80 + 60; ++x) {
            const uint8_t* p = image.data<uint8_t>() + (45 * image.width + x) * 4;
            if (p[0] != background[0] || p[1] != background[1] || p[2] != background[2]) ++wall;
        }
        EXPECT_GT(wall, 30u) << "panel " << third;
    }
}

} // namespace
} // namespace texel::test
