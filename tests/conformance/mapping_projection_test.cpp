// Projection mappings on a sphere, a cylinder and the (UV-less) teapot, GPU against a CPU
// reference per pixel at 128^2: the reference ray-casts the same triangles (mapping_raycast.h),
// takes the object-space hit point into the projection frame, computes the texture coordinate
// with engine/reference/mapping.h and samples the same image with the independent bilinear
// filter. The texture is a random 8x8 image, magnified, so every error in the coordinate shows
// and mip selection (not under test here) plays no part.
#include "engine/io/convert.h"
#include "engine/io/save_image.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/reference/mapping.h"
#include "engine/reference/sampling.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/mapping_reference.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"
#include "tests/harness/test_textures.h"

#include <map>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;

struct Case {
    std::string shape, mapping;
    bool lecture = false;
};

std::string caseName(const Case& c) {
    return c.shape + "_" + c.mapping + (c.lecture ? "_lecture" : "");
}

// Per shape: the projection frame (the cylinder's recipe maps its side to v in [0, 1]; the
// teapot's axis is tilted to exercise a general frame) and an object rotation, so object space
// differs from world space.
struct ShapeSetup {
    const char* axis;
    const char* centre;
    float scale;
};
ShapeSetup setupOf(const std::string& shape) {
    if (shape == "cylinder") return {"[0.0, 1.0, 0.0]", "[0.0, -1.0, 0.0]", 2.0f};
    if (shape == "teapot") return {"[0.3, 1.0, 0.2]", "[0.0, 0.1, 0.0]", 0.8f};
    return {"[0.0, 1.0, 0.0]", "[0.0, 0.0, 0.0]", 1.0f};
}

class MappingProjection : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(MappingProjection, MatchesRaycastReference) {
    const Case c = GetParam();
    const ShapeSetup setup = setupOf(c.shape);
    const std::filesystem::path texPath = testOutputDir() / "mapping_projection_texture.png";
    const ImageData texture = randomTexture(8, 11);
    saveImage(texPath, texture);
    const std::string toml = std::string(R"(
[camera]
position = [1.2, 1.6, 3.0]
target = [0.0, 0.0, 0.0]
fov = 42
[[mesh]]
shape = ")") + c.shape + R"("
rotate = [10.0, 25.0, 0.0]
[mesh.material]
texture = ")" + texPath.string() +
                             R"("
filter = "bilinear"
ambient = 1.0
specular = 0.0
mapping = ")" + c.mapping + R"("
inverse = ")" + (c.lecture ? "lecture" : "exact") +
                             R"("
projection_axis = )" + setup.axis +
                             R"(
projection_center = )" + setup.centre +
                             R"(
projection_scale = )" + std::to_string(setup.scale) +
                             R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
    const Scene scene = loadSceneText(toml, "mapping_projection", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;

    const Mesh mesh = c.shape == "teapot" ? makeTeapot(8, false) : makeShape(c.shape);
    const ImageData linear = convert(texture, PixelType::F32, ColorSpace::Linear, 4);
    const ProjectionReference ref = projectionReference(mesh, scene, linear, kSize, kSize);
    const uint64_t covered = ref.compared;
    std::printf("[ measured ] %s: %llu interior pixels compared\n", caseName(c).c_str(),
                (unsigned long long)covered);
    EXPECT_GT(covered, c.shape == "teapot" ? 2000u : 5000u); // the teapot is low: ~2,200 pixels
    // Tolerance as forward_quad: the GPU's 8-bit bilinear weights and one more rounding of the
    // sRGB encode give up to 1/255; a wrong frame, mirror, offset or formula misses by far more.
    checkImage("mapping_" + caseName(c), gpu, ref.image, Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0},
               &ref.mask);
}

std::vector<Case> allCases() {
    std::vector<Case> cases;
    for (const char* shape : {"sphere", "cylinder", "teapot"}) {
        for (const char* mapping : {"planar", "cylindrical", "spherical", "cube", "triplanar"})
            cases.push_back({shape, mapping, false});
        cases.push_back({shape, "cylindrical", true});
        cases.push_back({shape, "spherical", true});
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Shapes, MappingProjection, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             return caseName(info.param);
                         });

} // namespace
} // namespace texel::test
