// Displacement's screen-error levels on a detailed height map (tess_error_pixels; issue 20's
// last "procedural bump" bullet). A 1024^2 height image of 8-octave fBm (bumps down to a few
// texels) on the sphere, height_scale 0.15, drawn in the normals view: each tessellated image is
// compared with the vertex path on a 1024-cell grid (one vertex per texel: the reference
// geometry), RMSE over the image. With tess_error_bound = "samples" (3 quarter points an edge)
// the levels miss the bumps between the samples and the error hardly falls as the target
// tightens; with "range" (the height's own max - min over each edge and patch, from the min-max
// mip chain, passes/displacement/height_range.h) it falls with tess_error_pixels towards the
// uniform level 64's. The table is printed.
#include "engine/io/color.h"
#include "engine/io/save_image.h"
#include "engine/reference/noise.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace texel::test {
namespace {

class DisplacementLevels : public GpuTest {};

constexpr uint32_t kHeightSize = 1024, kSize = 192;

// A tileable 8-octave fBm over the image (the noise's lattice wraps every `period` cells).
std::filesystem::path writeDetailedHeight() {
    const std::filesystem::path file = testOutputDir() / "displacement_levels_height.png";
    std::filesystem::create_directories(file.parent_path());
    ImageData gray =
        ImageData::make(kHeightSize, kHeightSize, 1, PixelType::U8, ColorSpace::Linear);
    const ref::FbmParams params{8, 2.0, 0.6, 3};
    const double amplitude = ref::fbmAmplitude(params);
    for (uint32_t y = 0; y < kHeightSize; ++y)
        for (uint32_t x = 0; x < kHeightSize; ++x) {
            // 8 lattice cells across at octave 0, 1024 at octave 7: texel-scale detail.
            const glm::dvec3 p(8.0 * x / kHeightSize, 8.0 * y / kHeightSize, 0.37);
            const double h = 0.5 + 0.5 * ref::fbm(p, params).value / amplitude * 1.6;
            gray.bytes[size_t(y) * kHeightSize + x] =
                std::byte(uint8_t(std::lround(255.0 * std::clamp(h, 0.0, 1.0))));
        }
    saveImage(file, gray);
    return file;
}

Scene levelScene(const std::filesystem::path& height, const std::string& levels) {
    const std::string text = R"(
[camera]
position = [0.3, 0.5, 2.7]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
shape = "sphere"
[mesh.material]
technique = "displacement"
texture = "white"
height = ")" + height.string() +
                             R"("
height_scale = 0.15
displacement_view = "normals"
)" + levels + R"(
[output]
width = )" + std::to_string(kSize) +
                             "\nheight = " + std::to_string(kSize) +
                             "\nbackground = [0.0, 0.0, 0.0]\n";
    Scene scene = loadSceneText(text, "displacement_levels", testOutputDir());
    checkTechniques(scene);
    return scene;
}

double rmse(const ImageData& a, const ImageData& b) {
    const auto* pa = a.data<uint16_t>();
    const auto* pb = b.data<uint16_t>();
    double sum = 0;
    const size_t n = size_t(a.width) * a.height;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const double d =
                double(halfToFloat(pa[4 * i + c])) - double(halfToFloat(pb[4 * i + c]));
            sum += d * d;
        }
    return std::sqrt(sum / double(3 * n));
}

TEST_F(DisplacementLevels, RangeBoundErrorFallsWithTessErrorPixels) {
    const std::filesystem::path height = writeDetailedHeight();
    auto draw = [&](const std::string& levels) {
        return renderHdr(ctx(), allocator(), levelScene(height, levels));
    };
    const ImageData reference =
        draw("displacement_path = \"vertex\"\nvertex_grid = " + std::to_string(kHeightSize) + "\n");
    const double uniform64 = rmse(draw("tess_uniform_level = 64.0\n"), reference);
    std::printf("[ measured ] 1024^2 fBm height on the sphere (height_scale 0.15), normals view, "
                "RMSE against a 1024-cell vertex grid; uniform level 64: %.4f\n",
                uniform64);
    std::printf("[ measured ]   tess_error_pixels   samples   range\n");
    double previous = 1e9, samples025 = 0, range025 = 0, range8 = 0;
    for (double target : {8.0, 2.0, 1.0, 0.5, 0.25}) {
        char levels[128];
        std::snprintf(levels, sizeof levels, "tess_error_pixels = %g\n", target);
        const double s =
            rmse(draw(std::string(levels) + "tess_error_bound = \"samples\"\n"), reference);
        const double r =
            rmse(draw(std::string(levels) + "tess_error_bound = \"range\"\n"), reference);
        std::printf("[ measured ]   %17.2f   %7.4f   %.4f\n", target, s, r);
        EXPECT_LE(r, previous * 1.02) << target; // falls (allow 2 % of rasterization noise)
        previous = r;
        if (target == 8.0) range8 = r;
        if (target == 0.25) samples025 = s, range025 = r;
    }
    EXPECT_LT(range025, 0.6 * range8);            // the target matters
    EXPECT_LT(range025, 0.75 * samples025);       // and the bound sees what 3 samples miss
    EXPECT_LT(range025, 2.0 * uniform64 + 0.005); // near level 64 everywhere
}

} // namespace
} // namespace texel::test
