// --set overrides: they win over the file, parse as TOML with a string fallback, and the
// material.KEY shorthand reaches every mesh.
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_write.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

const char* twoMeshes = R"(technique = "forward"
[camera]
fov = 50
position = [0, 2, 5]
[[light]]
intensity = 1
[[mesh]]
shape = "cube"
[mesh.material]
texture = "stripes"
[[mesh]]
shape = "sphere"
)";

// A live change (changedScene) keeps the file the scene came from: the viewer's reload button
// and its screenshots beside the file were lost after the first panel edit.
TEST(SceneOverrides, ALiveChangeKeepsTheScenesFile) {
    test::ScratchDir dir;
    const std::string file = dir.write("s.toml", twoMeshes);
    const Scene s = loadScene(file, {});
    ASSERT_FALSE(s.file.empty());
    const Scene changed = changedScene(s, {"material.ambient=0.5"});
    EXPECT_EQ(changed.file, s.file);
    EXPECT_FLOAT_EQ(changed.meshes[0].material.ambient, 0.5f);
}

TEST(SceneOverrides, WinOverFileValues) {
    test::ScratchDir dir;
    std::string file = dir.write("s.toml", twoMeshes);
    Scene s = loadScene(file, {"camera.fov=40", "camera.position=[0,1,4]", "output.width=256",
                               "technique=deferred", "light.0.intensity=2.5"});
    EXPECT_FLOAT_EQ(s.camera.fov, 40);
    EXPECT_EQ(s.camera.position, glm::vec3(0, 1, 4));
    EXPECT_EQ(s.output.width, 256u);
    EXPECT_EQ(s.output.height, 720u);
    EXPECT_EQ(s.technique, "deferred");
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 2.5f);
}

TEST(SceneOverrides, LaterOverrideWins) {
    Scene s = loadScene("quad", {"camera.fov=30", "camera.fov=35"});
    EXPECT_FLOAT_EQ(s.camera.fov, 35);
}

TEST(SceneOverrides, ValuesParseAsTomlOrBareString) {
    test::ScratchDir dir;
    std::string file = dir.write("s.toml", twoMeshes);
    Scene s = loadScene(file, {"mesh.0.material.texture=uv-grid",
                               "mesh.1.material.texture=\"white\"", "name=my scene"});
    EXPECT_EQ(s.meshes[0].material.texture, "uv-grid");
    EXPECT_EQ(s.meshes[1].material.texture, "white");
    EXPECT_EQ(s.name, "my scene");
}

TEST(SceneOverrides, MaterialShorthandHitsEveryMesh) {
    test::ScratchDir dir;
    std::string file = dir.write("s.toml", twoMeshes);
    Scene s = loadScene(file, {"material.texture=uv-grid", "material.uv_scale=[2,3]"});
    ASSERT_EQ(s.meshes.size(), 2u);
    for (const MeshInstance& m : s.meshes) {
        EXPECT_EQ(m.material.texture, "uv-grid");
        EXPECT_EQ(m.material.uvScale, glm::vec2(2, 3));
    }
    Scene d = loadScene("default", {"material.filter=nearest"});
    for (const MeshInstance& m : d.meshes)
        EXPECT_EQ(m.material.filter, "nearest");
}

TEST(SceneOverrides, OverriddenTexturePathResolvesAgainstSceneFolder) {
    test::ScratchDir dir;
    std::string file = dir.write("sub/s.toml", twoMeshes);
    Scene s = loadScene(file, {"material.texture=img/brick.png"});
    std::filesystem::path expected =
        (std::filesystem::absolute(dir.path()) / "sub/img/brick.png").lexically_normal();
    EXPECT_EQ(s.meshes[1].material.texture, expected.string());
}

TEST(SceneOverrides, CreateMissingTablesAndAppend) {
    // quad has no lights: light.0 starts the array, light.1 appends.
    Scene s = loadScene("quad", {"light.0.type=point", "light.0.position=[0,2,2]",
                                 "light.1.intensity=0.5", "output.background=[1,1,1]"});
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, Light::Type::Point);
    EXPECT_EQ(s.lights[0].position, glm::vec3(0, 2, 2));
    EXPECT_EQ(s.lights[1].type, Light::Type::Directional);
    EXPECT_FLOAT_EQ(s.lights[1].intensity, 0.5f);
    EXPECT_EQ(s.output.background, glm::vec3(1));
}

TEST(SceneOverrides, SwitchMeshFromShapeToFileNeedsBoth) {
    // Setting file on a shape mesh leaves both set, which the mesh rule rejects...
    std::string msg = test::inputErrorOf([] { loadScene("sphere", {"mesh.0.file=a.obj"}); });
    EXPECT_NE(msg.find("'mesh.0'"), std::string::npos) << msg;
    // ...so the shape is replaced by another shape instead.
    Scene s = loadScene("sphere", {"mesh.0.shape=cube"});
    EXPECT_EQ(s.meshes[0].shape, "cube");
}

// Found by fuzz/scene_fuzzer: a value that is not UTF-8 made toml++'s own parse error escape
// the loader (not an InputError) through the bare-string fallback.
TEST(SceneOverrides, FuzzValueThatIsNotUtf8IsAnInputErrorNamingTheOverride) {
    const std::string bad = "mesh.0.scale=[1e9, 1\xbb, 1]";
    EXPECT_EQ(test::inputErrorOf([&] { loadSceneText(twoMeshes, "t.toml", ".", {bad}); }),
              "--set " + bad + ": not valid UTF-8");
    EXPECT_EQ(test::inputErrorOf([&] { loadSceneText(twoMeshes, "t.toml", ".", {"na\xffme=1"}); }),
              "--set na\xffme=1: not valid UTF-8");
}

} // namespace
} // namespace texel
