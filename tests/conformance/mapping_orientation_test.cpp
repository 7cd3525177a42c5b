// Orientation: the uv-grid function texture (red = 40 + 200 u, green = 40 + 200 v in sRGB
// bytes, between white grid lines) on each parametric surface, seen from outside. At known
// pixels the decoded (u, v) must equal the ray-cast reference coordinate, and u must grow to
// the right and v downwards (shapes.h: "seen from outside, u grows to the right and v grows
// downwards"; the projection mappings follow the same rule, docs/mapping.md).
#include "engine/mesh/shapes.h"
#include "engine/reference/mapping.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/harness/gpu_test.h"

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;

struct OrientationCase {
    std::string shape, mapping, camera; // camera: TOML lines
    std::string projection = "";        // material lines
};

class MappingOrientation : public GpuTest, public ::testing::WithParamInterface<OrientationCase> {};

TEST_P(MappingOrientation, UGrowsRightVGrowsDown) {
    const OrientationCase c = GetParam();
    const std::string toml = c.camera + R"(
fov = 40
[[mesh]]
shape = ")" + c.shape + R"("
[mesh.material]
texture = "uv-grid"
ambient = 1.0
specular = 0.0
mapping = ")" + c.mapping + R"("
)" + c.projection + R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
    const Scene scene = loadSceneText(toml, "mapping_orientation", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;
    const Mesh mesh = makeShape(c.shape);
    const MeshRaycaster caster(mesh, scene.meshes[0].transform());
    const Material& m = scene.meshes[0].material;
    const ref::Frame frame = ref::makeFrame(glm::dvec3(m.projectionAxis),
                                            glm::dvec3(m.projectionCenter), m.projectionScale);

    auto expected = [&](uint32_t x, uint32_t y, bool& hit) {
        const Hit h = caster.cast(pixelRay(scene.camera, kSize, kSize, x, y));
        hit = h.hit;
        glm::dvec2 uv = c.mapping == "uv" ? h.uv
                                          : ref::textureCoordinate(c.mapping == "spherical"
                                                                       ? ref::MapMode::Spherical
                                                                       : ref::MapMode::Cylindrical,
                                                                   false, frame.point(h.position));
        return uv - glm::floor(uv);
    };
    // A pixel of the 9x9 block around (x, y) inside a grid cell by the reference coordinate,
    // clear of the lines (3/64 of a cell) by more than a pixel's footprint (~0.02-0.05 of a
    // cell here: the lines are antialiased, so pixels they partly cover mix in white), not in
    // the first cell (its diagonal); returns the GPU's decoded (u, v) and the reference's.
    auto decode = [&](uint32_t x, uint32_t y, glm::dvec2& uv, glm::dvec2& want) {
        for (uint32_t k = 0; k < 81; ++k) {
            const uint32_t px = x - 4 + k % 9, py = y - 4 + k / 9;
            bool hit = false;
            want = expected(px, py, hit);
            if (!hit) continue;
            const glm::dvec2 cell = want * 8.0 - glm::floor(want * 8.0);
            if (cell.x < 0.12 || cell.x > 0.94 || cell.y < 0.12 || cell.y > 0.94 ||
                (want.x < 0.125 && want.y < 0.125))
                continue;
            const uint8_t* p = gpu.data<uint8_t>() + (py * kSize + px) * 4;
            uv = glm::dvec2((p[0] - 40.0) / 200.0, (p[1] - 40.0) / 200.0);
            return true;
        }
        return false;
    };
    // b - a on the circle (u and v repeat): positive when b is a little past a.
    auto ahead = [](double a, double b) { return (b - a) - std::round(b - a); };

    double worst = 0;
    int checked = 0;
    const uint32_t mid = kSize / 2, step = 12;
    glm::dvec2 at[3][3];
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const uint32_t x = mid - step + i * step, y = mid - step + j * step;
            glm::dvec2 want;
            ASSERT_TRUE(decode(x, y, at[j][i], want))
                << "no grid-cell pixel near " << x << "," << y;
            worst = std::max(worst, glm::length(at[j][i] - want));
            ++checked;
        }
    std::printf("[ measured ] %s/%s: |decoded uv - reference uv| <= %.4f over %d known pixels; u "
                "%.3f -> %.3f "
                "left to right, v %.3f -> %.3f top to bottom\n",
                c.shape.c_str(), c.mapping.c_str(), worst, checked, at[1][0].x, at[1][2].x,
                at[0][1].y, at[2][1].y);
    // One sRGB byte is 1/200 of u; rounding in the sRGB decode/encode and the 8-bit output
    // stay within a few bytes: 0.02 (a mirror or a half-turn offset is off by ~0.1 to 1).
    EXPECT_LT(worst, 0.02);
    EXPECT_GT(ahead(at[1][0].x, at[1][1].x), 0.0);
    EXPECT_GT(ahead(at[1][1].x, at[1][2].x), 0.0);
    EXPECT_GT(ahead(at[0][1].y, at[1][1].y), 0.0);
    EXPECT_GT(ahead(at[1][1].y, at[2][1].y), 0.0);
}

const std::string kFront = "[camera]\nposition = [0.0, 0.0, 3.5]\ntarget = [0.0, 0.0, 0.0]\n";
const std::string kAbove =
    "[camera]\nposition = [0.0, 3.5, 0.0]\ntarget = [0.0, 0.0, 0.0]\nup = [0.0, 0.0, -1.0]\n";

INSTANTIATE_TEST_SUITE_P(
    Surfaces, MappingOrientation,
    ::testing::Values(
        OrientationCase{"plane", "uv", kAbove}, OrientationCase{"sphere", "uv", kFront},
        OrientationCase{"cylinder", "uv", kFront}, OrientationCase{"torus", "uv", kFront},
        OrientationCase{"cube", "uv", kFront}, OrientationCase{"sphere", "spherical", kFront},
        OrientationCase{"sphere", "cylindrical", kFront,
                        // v = (1 - y) / 2: the sphere once, top to bottom
                        "projection_center = [0.0, -1.0, 0.0]\nprojection_scale = 2.0\n"}),
    [](const ::testing::TestParamInfo<OrientationCase>& info) {
        return info.param.shape + "_" + info.param.mapping;
    });

} // namespace
} // namespace texel::test
