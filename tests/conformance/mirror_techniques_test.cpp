// The planar mirror shows every technique as that technique renders itself (issue 19: "the
// reflected image of a bump- or relief-mapped mesh equals that technique's own render from the
// virtual camera"): a mirror floor under a bump-mapped sphere and a relief-mapped torus (exact
// silhouette). On the mirror's pixels the frame must equal the render of the scene without the
// floor by the reflected camera (eye, target and up reflected about the floor: a proper
// camera), flipped left to right — the reflection's handedness. The mirror's pixels are those a
// second frame with mirror_tint 0.5 changes.
// And the mirror's view leaves out the draws it cannot show (passes/frame/view_culling.h): of a
// sphere reflected in the mirror, one whose reflection straddles the view's edge, one outside
// its frustum and one behind the mirror, each of its own technique so that the view's passes
// name the draws it records, only the first two are recorded, and the reflection still equals
// the virtual camera's render.
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/mirror_reference.h"
#include "tests/conformance/synthetic_environment.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <set>

namespace texel::test {
namespace {

constexpr uint32_t kW = 160, kH = 96;

std::string sceneText(const std::filesystem::path& env, const std::string& floor) {
    return R"([camera]
position = [0, 1.5, 5.2]
target = [0, 0.5, 0]
fov = 40
[environment]
file = ")" +
           env.string() +
           R"("
[[light]]
type = "directional"
direction = [-0.45, -0.8, -0.5]
intensity = 1.2
)" + floor +
           R"([[mesh]]
shape = "sphere"
translate = [-1.1, 0.75, 0]
scale = [0.6, 0.6, 0.6]
[mesh.material]
technique = "bump"
texture = "white"
color = [0.85, 0.4, 0.25]
uv_scale = [12, 6]
height = "sine"
height_scale = 0.12
height_bias = -0.5
specular = 0.3
[[mesh]]
shape = "torus"
translate = [1.0, 0.8, 0]
rotate = [60, 0, 0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
technique = "relief"
texture = "checker"
uv_scale = [8, 2]
height = "box"
height_scale = 0.1
height_bias = -1
parallax_silhouette = "exact"
[output]
width = 160
height = 96
)";
}

std::string mirrorFloor(double tint) {
    return "[[mesh]]\nshape = \"plane\"\nscale = [3, 1, 3]\n[mesh.material]\ntechnique = "
           "\"mirror\"\nmirror_tint = " +
           std::to_string(tint) + "\n";
}

class MirrorTechniques : public GpuTest {};

TEST_F(MirrorTechniques, ReflectionEqualsEachTechniquesRenderFromTheVirtualCamera) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("mirror_techniques", 256, 128);
    const std::filesystem::path& dir = sky.dir;
    const std::filesystem::path& env = sky.file;
    const ImageData full =
        renderHdr(ctx(), allocator(), loadSceneText(sceneText(env, mirrorFloor(1)), "m", dir));
    const ImageData dim =
        renderHdr(ctx(), allocator(), loadSceneText(sceneText(env, mirrorFloor(0.5)), "m", dir));
    const ImageData reference = virtualCameraRender(
        ctx(), allocator(), loadSceneText(sceneText(env, ""), "m_virtual", dir));
    const MirrorComparison m = compareOnTheMirror(full, dim, reference);
    // The objects' share of the mirror (not vacuous): where a floor alone shows otherwise.
    uint32_t reflectedObjects = 0;
    {
        const ImageData noObjects = renderHdr(ctx(), allocator(),
                                              loadSceneText(R"([camera]
position = [0, 1.5, 5.2]
target = [0, 0.5, 0]
fov = 40
[environment]
file = ")" + env.string() + R"("
)" + mirrorFloor(1) + "[output]\nwidth = 160\nheight = 96\n",
                                                            "m_empty", dir));
        for (uint32_t y = 0; y < kH; ++y)
            for (uint32_t x = 0; x < kW; ++x)
                if (maxDiff(hdrTexel(full, x, y), hdrTexel(dim, x, y)) >= 1e-3 &&
                    maxDiff(hdrTexel(full, x, y), hdrTexel(noObjects, x, y)) > 0.02)
                    ++reflectedObjects;
    }
    std::printf("[ measured ] mirror floor vs the flipped render from the virtual camera: %u "
                "mirror pixels (%u showing the bump sphere or the relief torus), max difference "
                "%.4f, mean %.5f, %u above 0.02\n",
                m.pixels, reflectedObjects, m.worst, m.sum / std::max(1u, m.pixels), m.over);
    EXPECT_GT(m.pixels, 3000u);
    EXPECT_GT(reflectedObjects, 400u);
    // Rasterization's tie rule is not symmetric under the flip, so an outline pixel may change
    // owner; everything else is the same shading of the same points along the same rays.
    EXPECT_LE(m.over, m.pixels / 100);
    if (m.over > m.pixels / 100) {
        saveImage(dir / "full.exr", full);
        saveImage(dir / "reference.exr", reference);
    }
}

// Camera at (0, 1, 4) looking along -z with fov 45 (rows +-22.5 degrees): the floor fills the
// rows from -8.1 degrees down, and the mirror's view is the main frustum reflected about it,
// so a point is in that view when its image below the floor is in the main frustum.
//   mesh 1, forward: image (0, -0.5, -1) at -16.7 degrees: reflected.
//   mesh 2, bump: image (-1.2, -0.25, 1) at -22.6 degrees, radius 0.3: across the bottom edge.
//   mesh 3, facets: above the camera's view of the floor, image (1.2, -2.2, 0) at -38.7
//           degrees: wholly outside the mirror's view (its box too), but in the main view.
//   mesh 4, pattern: under the floor, behind the mirror's oblique near plane.
std::string cullingScene(const std::filesystem::path& env, double tint, bool floor,
                         bool underFloor) {
    std::string text = R"([camera]
position = [0, 1, 4]
target = [0, 1, 0]
fov = 45
[environment]
file = ")" + env.string() +
                       R"("
[[light]]
type = "directional"
direction = [-0.45, -0.8, -0.5]
)";
    if (floor)
        text += "[[mesh]]\nshape = \"plane\"\nscale = [3, 1, 3]\n[mesh.material]\ntechnique = "
                "\"mirror\"\nmirror_tint = " +
                std::to_string(tint) + "\n";
    text += R"([[mesh]]
shape = "sphere"
translate = [0, 0.5, -1]
scale = [0.4, 0.4, 0.4]
[mesh.material]
texture = "checker"
[[mesh]]
shape = "sphere"
translate = [-1.2, 0.25, 1]
scale = [0.3, 0.3, 0.3]
[mesh.material]
technique = "bump"
texture = "white"
uv_scale = [8, 4]
height_scale = 0.05
[[mesh]]
shape = "sphere"
translate = [1.2, 2.2, 0]
scale = [0.3, 0.3, 0.3]
[mesh.material]
technique = "facets"
)";
    if (underFloor)
        text += R"([[mesh]]
shape = "sphere"
translate = [-0.5, -1.0, -1]
scale = [0.3, 0.3, 0.3]
[mesh.material]
technique = "pattern"
)";
    return text + "[output]\nwidth = 160\nheight = 96\n";
}

TEST_F(MirrorTechniques, MirrorViewRecordsOnlyTheDrawsItsFrustumCanShow) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("mirror_culling", 256, 128);
    const std::filesystem::path& dir = sky.dir;
    const std::filesystem::path& env = sky.file;
    const Scene scene = loadSceneText(cullingScene(env, 1, true, true), "m_cull", dir);
    const RenderResult result = renderFrame(ctx(), allocator(), scene, {.timings = true});
    std::set<std::string> mainPasses, mirrorPasses;
    for (const PassTiming& t : result.timings) {
        if (t.name.rfind("mirror 0: ", 0) == 0)
            mirrorPasses.insert(t.name.substr(10));
        else
            mainPasses.insert(t.name);
    }
    std::string recorded;
    for (const std::string& name : mirrorPasses)
        recorded += (recorded.empty() ? "" : ", ") + name;
    std::printf("[ measured ] the mirror's view records: %s\n", recorded.c_str());
    for (const char* technique : {"forward", "bump", "facets", "pattern"})
        EXPECT_TRUE(mainPasses.count(technique)) << "the main view draws every mesh: " << technique;
    EXPECT_TRUE(mirrorPasses.count("forward")) << "the reflected sphere";
    EXPECT_TRUE(mirrorPasses.count("bump")) << "the sphere across the view's edge";
    EXPECT_FALSE(mirrorPasses.count("facets")) << "outside the mirror's frustum";
    EXPECT_FALSE(mirrorPasses.count("pattern")) << "behind the mirror";

    // The picture: on the mirror's pixels (those a tint of 0.5 changes), the reflection equals
    // the flipped render of the scene above the floor from the virtual camera, which draws every
    // mesh it can (the facets sphere included; the one under the floor is behind the mirror).
    const ImageData& full = result.hdr;
    const ImageData dim = renderHdr(
        ctx(), allocator(), loadSceneText(cullingScene(env, 0.5, true, true), "m_cull", dir));
    const ImageData reference = virtualCameraRender(
        ctx(), allocator(),
        loadSceneText(cullingScene(env, 1, false, false), "m_cull_virtual", dir));
    const MirrorComparison m = compareOnTheMirror(full, dim, reference);
    std::printf("[ measured ] culled mirror view vs the flipped virtual-camera render: %u mirror "
                "pixels, max difference %.4f, %u above 0.02\n",
                m.pixels, m.worst, m.over);
    EXPECT_GT(m.pixels, 3000u);
    EXPECT_LE(m.over, m.pixels / 100);
    if (m.over > m.pixels / 100) {
        saveImage(dir / "full.exr", full);
        saveImage(dir / "reference.exr", reference);
    }
}

} // namespace
} // namespace texel::test
