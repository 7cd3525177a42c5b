// Projection mappings on the real assets (../shared/assets; skipped without them): the Utah
// teapot OBJ, which has no texture coordinates, and the earth image on a sphere. Same CPU
// reference as the MappingProjection tests (mapping_reference.h): ray-cast the same triangles,
// map the hit point, sample bilinearly.
#include "engine/io/convert.h"
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/mesh/obj_loader.h"
#include "engine/mesh/shapes.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/mapping_reference.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"
#include "tests/harness/test_textures.h"

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;

class MappingAssets : public GpuTest, public ::testing::WithParamInterface<const char*> {};

std::string sceneText(const std::string& mesh, const std::string& texture,
                      const std::string& mapping, const std::string& frame) {
    return R"(
[camera]
position = [1.2, 1.6, 3.0]
target = [0.0, 0.0, 0.0]
fov = 42
[[mesh]]
)" + mesh + R"(
rotate = [10.0, 25.0, 0.0]
[mesh.material]
texture = ")" +
           texture + R"("
filter = "bilinear"
ambient = 1.0
specular = 0.0
mapping = ")" +
           mapping + R"("
)" + frame +
           R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

// teapot.obj spans x in [-16, 16], y in [-7.9, 7.9]: scaled by 1/16 it fits the unit view.
TEST_P(MappingAssets, TeapotObjWithoutUVs) {
    TEXEL_REQUIRE_ASSETS();
    const std::filesystem::path obj = assetsDir() / "meshes" / "teapot.obj";
    const std::filesystem::path texPath = testOutputDir() / "mapping_assets_texture.png";
    const ImageData texture = randomTexture(8, 23);
    saveImage(texPath, texture);
    const std::string mesh = "file = \"" + obj.string() + "\"\nscale = [0.0625, 0.0625, 0.0625]";
    const Scene scene =
        loadSceneText(sceneText(mesh, texPath.string(), GetParam(),
                                "projection_axis = [0.0, 1.0, 0.2]\nprojection_scale = 12.0"),
                      "mapping_assets", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;

    const Mesh teapot = loadObj(obj);
    ASSERT_FALSE(teapot.hasUVs);
    const ProjectionReference ref = projectionReference(
        teapot, scene, convert(texture, PixelType::F32, ColorSpace::Linear, 4), kSize, kSize);
    std::printf("[ measured ] teapot.obj %s: %llu interior pixels compared\n", GetParam(),
                (unsigned long long)ref.compared);
    EXPECT_GT(ref.compared, 2000u);
    // As MappingProjection: 8-bit bilinear weights plus one sRGB rounding give up to 1/255.
    checkImage(std::string("mapping_assets_teapot_") + GetParam(), gpu, ref.image,
               Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0}, &ref.mask);
}

INSTANTIATE_TEST_SUITE_P(Mappings, MappingAssets,
                         ::testing::Values("planar", "cylindrical", "spherical", "cube",
                                           "triplanar"));

// earth.jpg (512x256, equirectangular) on the unit sphere with the exact spherical inverse.
// At 128^2 the texture is slightly minified in the middle (~80 px for 256 columns), so the
// bilinear-only sampler (no mips) is compared with the CPU bilinear sample at the same
// coordinate; measured max 1/255 like the magnified cases, so the same tolerance holds.
class MappingAssetsEarth : public GpuTest {};

TEST_F(MappingAssetsEarth, EarthJpgOnASphere) {
    TEXEL_REQUIRE_ASSETS();
    const std::filesystem::path earth = assetsDir() / "earth" / "earth.jpg";
    const Scene scene =
        loadSceneText(sceneText("shape = \"sphere\"", earth.string(), "spherical", ""),
                      "mapping_assets_earth", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;

    LoadOptions options;
    options.type = PixelType::F32;
    options.colorSpace = ColorSpace::SRGB; // a colour map: decoded to linear
    options.channels = 4;
    const ImageData linear = loadImage(earth, options);
    const ProjectionReference ref =
        projectionReference(makeShape("sphere"), scene, linear, kSize, kSize);
    EXPECT_GT(ref.compared, 5000u);
    checkImage("mapping_assets_earth", gpu, ref.image, Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0},
               &ref.mask);
}

} // namespace
} // namespace texel::test
