// The atan2 seam. A sphere with the function checker under spherical and cylindrical mapping,
// the seam u = 1 -> 0 facing the camera as a vertical line down the image centre (turned by
// 0.6 degrees so that it crosses 2x2 pixel quads instead of running between them, where no
// derivative would see it). The CPU
// reference is the analytic box-filtered checker over the footprint from the true, wrapped
// coordinate differences between neighbouring pixel rays (as dFdx pairs pixels in a 2x2 quad).
// Measure: the mean |GPU - reference| of each pixel column (interior pixels only, columns with
// >= 8 of them); a column "stands out" by its mean minus the median over columns. With
// seam = naive the derivative across the jump is ~1, the footprint spans all 8 cells and the
// seam column turns flat grey; with seam = fixed no column may stand out.
#include "engine/io/convert.h"
#include "engine/io/save_image.h"
#include "engine/mesh/shapes.h"
#include "engine/reference/mapping.h"
#include "engine/reference/mapping_textures.h"
#include "engine/reference/mip_chain.h"
#include "engine/render/builtin_textures.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"

#include <algorithm>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;

struct SeamResult {
    double standout = 0, median = 0;
    uint32_t column = 0;
    ImageDiff diff;
};

// texture: "checker" (the analytic function, box-filtered over the footprint) or
// "baked:checker" (the same pattern as a 256^2 image, mipmapped, sampled trilinearly: the
// case where the jump makes the sampler pick the smallest mip).
SeamResult renderAndMeasure(Context& ctx, Allocator& allocator, const std::string& mapping,
                            const std::string& seam, const std::string& texture) {
    const bool image = texture != "checker";
    const std::string toml = R"(
[camera]
position = [3.2, 0.0, 0.0]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
shape = "sphere"
rotate = [0.0, 0.6, 0.0]
[mesh.material]
texture = ")" + texture + R"("
filter = "trilinear"
ambient = 1.0
specular = 0.0
mapping = ")" + mapping + R"("
seam = ")" + seam + R"("
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
    const Scene scene = loadSceneText(toml, "mapping_seam", testOutputDir());
    FrameRenderer renderer(ctx, allocator, scene);
    const ImageData gpu = renderer.render().display;

    const Mesh mesh = makeShape("sphere");
    if (std::getenv("TEXEL_SAVE_SEAM"))
        saveImage(testOutputDir() / ("seam_" + mapping + "_" + seam + ".png"), gpu);
    const std::vector<Hit> hits =
        MeshRaycaster(mesh, scene.meshes[0].transform()).castImage(scene.camera, kSize, kSize);
    const ref::Frame frame = ref::makeFrame({0, 1, 0}, {0, 0, 0}, 1);
    const ref::MapMode mode =
        mapping == "spherical" ? ref::MapMode::Spherical : ref::MapMode::Cylindrical;
    auto uvAt = [&](uint32_t x, uint32_t y) {
        return ref::textureCoordinate(mode, false, frame.point(hits[y * kSize + x].position));
    };
    auto difference = [](glm::dvec2 a, glm::dvec2 b) {
        glm::dvec2 d = b - a;
        d.x -= std::round(d.x); // u is periodic: the true step, not the jump
        return d;
    };

    // The image case's reference: the CPU box mip chain of the same baked pixels, sampled
    // trilinearly at the isotropic level of detail of the true footprint (Vulkan's
    // lambda = log2 max(|dx|, |dy|) in texels).
    constexpr uint32_t kBakedSize = 256;
    const MipChain chain = image ? buildMipChain(convert(makeBuiltinTexture("checker", kBakedSize),
                                                         PixelType::F32, ColorSpace::Linear, 4))
                                 : MipChain{};
    ImageData reference = ImageData::make(kSize, kSize, 4, PixelType::U8, ColorSpace::SRGB);
    ImageData mask = ImageData::make(kSize, kSize, 1, PixelType::U8, ColorSpace::Linear);
    std::vector<double> columnSum(kSize, 0.0);
    std::vector<int> columnCount(kSize, 0);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            // The quad's pixel pair, like dFdx/dFdy: (x0, x0 + 1) and (y0, y0 + 1).
            const uint32_t x0 = x & ~1u, y0 = y & ~1u;
            bool compare = interiorPixel(hits, kSize, kSize, x, y) &&
                           interiorPixel(hits, kSize, kSize, x0, y0) &&
                           hits[y * kSize + x0 + 1].hit && hits[(y0 + 1) * kSize + x].hit;
            glm::dvec3 color(0);
            if (hits[y * kSize + x].hit) {
                const glm::dvec2 uv = uvAt(x, y);
                glm::dvec2 w(1.0), dx(0.0), dy(0.0);
                if (compare) {
                    dx = difference(uvAt(x0, y), uvAt(x0 + 1, y));
                    dy = difference(uvAt(x, y0), uvAt(x, y0 + 1));
                    w = ref::footprintWidth(dx, dy);
                }
                if (image) {
                    const double rho = std::max(glm::length(dx), glm::length(dy)) * kBakedSize;
                    const float lod = float(std::log2(std::max(rho, 1e-6)));
                    color = glm::dvec3(sampleTrilinear(chain, glm::vec2(uv), lod, Wrap::Repeat));
                } else {
                    color = ref::functionTexture("checker", uv, w);
                }
                // Within a pixel of the poles u sweeps a whole turn: nothing to compare there.
                const glm::dvec3 q = frame.point(hits[y * kSize + x].position);
                if (std::hypot(q.x, q.y) < 0.05) compare = false;
            }
            storeSrgb(reference, x, y, color);
            mask.data<uint8_t>()[y * kSize + x] = compare ? 255 : 0;
            if (compare) {
                const uint8_t* a = gpu.data<uint8_t>() + (y * kSize + x) * 4;
                const uint8_t* b = reference.data<uint8_t>() + (y * kSize + x) * 4;
                double e = 0;
                for (int i = 0; i < 3; ++i)
                    e += std::abs(int(a[i]) - int(b[i])) / 255.0 / 3.0;
                columnSum[x] += e;
                ++columnCount[x];
            }
        }
    SeamResult r;
    std::vector<double> means;
    std::vector<uint32_t> columns;
    for (uint32_t x = 0; x < kSize; ++x)
        if (columnCount[x] >= 8)
            means.push_back(columnSum[x] / columnCount[x]), columns.push_back(x);
    std::vector<double> sorted = means;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    r.median = sorted[sorted.size() / 2];
    const size_t worst = std::max_element(means.begin(), means.end()) - means.begin();
    r.standout = means[worst] - r.median;
    r.column = columns[worst];
    // The whole image too, for the record (and saved when the fixed version fails).
    // Image: the GPU's level of detail is an approximation of the true footprint's (and its
    // 8-bit filtering), so the whole-image bound is looser; the column measure is what matters.
    const Tolerance fixedTolerance = image ? Tolerance{16.0 / 255.0, 0.02, 4.0 / 255.0}
                                           : Tolerance{8.0 / 255.0, 0.01, 2.0 / 255.0};
    r.diff =
        checkImage("mapping_seam_" + mapping + "_" + seam + (image ? "_image" : ""), gpu, reference,
                   seam == "fixed" ? fixedTolerance : Tolerance{1.0, 1.0, 1.0}, &mask);
    std::printf("[ measured ] seam %s/%s %s: worst column %u stands out by %.4f (mean |diff| there "
                "%.4f, median "
                "column %.4f)\n",
                mapping.c_str(), seam.c_str(), texture.c_str(), r.column, r.standout, means[worst],
                r.median);
    return r;
}

class MappingSeam : public GpuTest,
                    public ::testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(MappingSeam, FixedHasNoStandoutColumnNaiveDoes) {
    const auto& [mapping, texture] = GetParam();
    const SeamResult fixed = renderAndMeasure(ctx(), allocator(), mapping, "fixed", texture);
    const SeamResult naive = renderAndMeasure(ctx(), allocator(), mapping, "naive", texture);
    // The seam is at the image centre (u = 0 faces +X, where the camera is).
    EXPECT_NEAR(double(naive.column), kSize / 2.0, 2.0);
    // A grey column over black/white checks is off by ~0.3 on average (measured 0.30-0.32); the
    // fixed one only by footprint differences at cell edges near the silhouette (measured
    // 0.005-0.006, 5x under the bound).
    // Image textures (trilinear): naive picks the smallest mips on the seam column, measured
    // 0.22 (spherical) and 0.066 (cylindrical, whose seam pixels keep more of the pattern);
    // fixed 0.005-0.006. So: naive > 0.05 and at least 5x the fixed version.
    const bool image = texture != "checker";
    EXPECT_GT(naive.standout, image ? 0.05 : 0.15);
    EXPECT_GT(naive.standout, 5.0 * fixed.standout);
    EXPECT_LT(fixed.standout, 0.03);
}

std::string seamCaseName(const ::testing::TestParamInfo<MappingSeam::ParamType>& info) {
    return std::get<0>(info.param) +
           (std::get<1>(info.param) == "checker" ? "_function" : "_image");
}

INSTANTIATE_TEST_SUITE_P(Mappings, MappingSeam,
                         ::testing::Combine(::testing::Values("spherical", "cylindrical"),
                                            ::testing::Values("checker", "baked:checker")),
                         seamCaseName);

} // namespace
} // namespace texel::test
