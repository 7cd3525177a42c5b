// One pattern image read the same way by the three that sample it -- texture mapping (technique
// pattern), detail polygons and projected decals -- and the way docs/scene.md "Pattern images"
// says: a gray file without alpha is alpha = byte / 255 as data, not sRGB-decoded. The image is
// two flat halves (bytes 64 and 191) written by the test; every draw is unlit (ambient 1,
// specular 0, colour red), so a pixel deep inside a half is, in linear HDR,
//   pattern:   mix(white, red, a)            -> green = 1 - a
//   polygons:  mix(white surface, red, a)    -> green = 1 - a
//   projected: white surface * mix(1, red, a) -> green = 1 - a
// with a = 64/255 or 191/255. Were the alpha sRGB-decoded, a would be 0.051 or 0.521: the
// greens 0.75 / 0.25 against 0.95 / 0.48 tell them apart. Tolerance 1/255 for the 8-bit alpha
// and the half-float target.
#include "engine/core/image_data.h"
#include "engine/scene/scene_loader.h"
#include "tests/conformance/decal_reference.h"

#include <cstdio>

namespace texel::test {
namespace {

class PatternImage : public GpuTest {};

std::filesystem::path writeHalves() {
    ImageData img = ImageData::make(16, 16, 1, PixelType::U8, ColorSpace::Linear);
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x)
            img.data<uint8_t>()[y * 16 + x] = x < 8 ? 64 : 191;
    const std::filesystem::path path = testOutputDir() / "pattern_halves.png";
    saveImage(path, img);
    return path;
}

// A camera straight down on the plane y = 0 (3 x 3 units, u along +X), screen right = +X.
std::string sceneText(const std::string& material, const std::string& decal) {
    return "[camera]\nposition = [0.0, 4.0, 0.0]\ntarget = [0.0, 0.0, 0.0]\n"
           "up = [0.0, 0.0, -1.0]\nfov = 45\n"
           "[[mesh]]\nshape = \"plane\"\nscale = [1.5, 1.0, 1.5]\n[mesh.material]\n"
           "ambient = 1.0\nspecular = 0.0\n" +
           material + "\n" + decal +
           "\n[output]\nwidth = 128\nheight = 128\nbackground = [0.0, 0.0, 0.0]\n";
}

TEST_F(PatternImage, ThreeConsumersReadGrayAsLinearAlpha) {
    const std::string path = writeHalves().string();
    const std::string white = "texture = \"white\"\ncolor = [1.0, 1.0, 1.0]\n";
    // outline is the detail polygons' only (a projected decal with it is an input error).
    const std::string decal = "[[decal]]\nmesh = 0\nuv = [0.5, 0.5]\nsize = [3.0, 3.0]\n"
                              "color = [1.0, 0.0, 0.0]\npattern = \"" +
                              path + "\"\n";
    struct Case {
        const char* name;
        std::string text;
    };
    const Case cases[] = {
        {"pattern",
         sceneText("technique = \"pattern\"\ncolor = [1.0, 0.0, 0.0]\npattern = \"" + path + "\"\n",
                   "")},
        {"polygons", sceneText(white, decal + "outline = \"quad\"\n")},
        {"projected", sceneText(white, decal + "kind = \"projected\"\ndepth = 1.0\n")},
    };
    for (const Case& c : cases) {
        const Scene scene = loadSceneText(c.text, c.name, ".");
        const RenderResult r = decal::render(ctx(), allocator(), scene);
        saveImage(testOutputDir() / (std::string("pattern_image_") + c.name + ".png"), r.display);
        // Image x runs along u, +X, screen right: a pixel in the left quarter is deep in the
        // 64 half, one in the right quarter deep in the 191 half.
        const glm::vec3 left = decal::hdrPixel(r.hdr, 64 * 128 + 28);
        const glm::vec3 right = decal::hdrPixel(r.hdr, 64 * 128 + 100);
        const float hi = left.g, lo = right.g;
        const float expectLo = 1 - 191.0f / 255, expectHi = 1 - 64.0f / 255;
        std::printf("[ measured ] %s: green %.4f and %.4f (expected %.4f and %.4f; sRGB-decoded "
                    "alpha would give %.4f and %.4f); red %.4f %.4f\n",
                    c.name, lo, hi, expectLo, expectHi, 1 - 0.5209f, 1 - 0.0513f, left.r, right.r);
        EXPECT_NEAR(lo, expectLo, 1.0 / 255) << c.name;
        EXPECT_NEAR(hi, expectHi, 1.0 / 255) << c.name;
        EXPECT_NEAR(left.r, 1.0, 1.0 / 255) << c.name;
        EXPECT_NEAR(right.r, 1.0, 1.0 / 255) << c.name;
    }
}

} // namespace
} // namespace texel::test
