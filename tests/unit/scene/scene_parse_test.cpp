// Parsing complete scene files: every key lands in the right field, paths resolve, and the
// built-in scenes and the documented example load.
#include "engine/core/assets_folder.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_paths.h"
#include "scene_test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace texel {
namespace {

const char* fullScene = R"(name = "full"
technique = "forward"

[camera]
position = [1, 2, 3]
target = [0, 0.5, 0]
up = [0, 1, 0]
fov = 60
near = 0.5
far = 50

[[light]]
type = "directional"
direction = [0, -1, 0]
color = [1, 0.5, 0.25]
intensity = 2

[[light]]
type = "point"
position = [1, 5, 1]
intensity = 0.5

[[mesh]]
shape = "torus"
translate = [1, 0, -1]
rotate = [0, 45, 0]
scale = [2, 2, 2]
[mesh.material]
texture = "stripes"
color = [0.5, 0.6, 0.7]
ambient = 0.2
specular = 0.8
shininess = 16
uv_scale = [4, 2]
uv_rotate = 30
filter = "nearest"

[[mesh]]
file = "models/teapot.obj"
[mesh.material]
texture = "textures/wood.png"

[output]
width = 640
height = 480
background = [0.1, 0.2, 0.3]
exposure = 1.5
)";

TEST(SceneParse, FullExample) {
    test::ScratchDir dir;
    Scene s = loadScene(dir.write("full.toml", fullScene), {});
    EXPECT_EQ(s.name, "full");
    EXPECT_EQ(s.technique, "forward");
    EXPECT_EQ(s.camera.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.camera.target, glm::vec3(0, 0.5f, 0));
    EXPECT_FLOAT_EQ(s.camera.fov, 60);
    EXPECT_FLOAT_EQ(s.camera.near, 0.5f);
    EXPECT_FLOAT_EQ(s.camera.far, 50);

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, Light::Type::Directional);
    EXPECT_EQ(s.lights[0].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[0].color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 2);
    EXPECT_EQ(s.lights[1].type, Light::Type::Point);
    EXPECT_EQ(s.lights[1].position, glm::vec3(1, 5, 1));
    EXPECT_FLOAT_EQ(s.lights[1].intensity, 0.5f);

    ASSERT_EQ(s.meshes.size(), 2u);
    const MeshInstance& torus = s.meshes[0];
    EXPECT_EQ(torus.shape, "torus");
    EXPECT_EQ(torus.translate, glm::vec3(1, 0, -1));
    EXPECT_EQ(torus.rotate, glm::vec3(0, 45, 0));
    EXPECT_EQ(torus.scale, glm::vec3(2));
    EXPECT_EQ(torus.material.texture, "stripes");
    EXPECT_EQ(torus.material.color, glm::vec3(0.5f, 0.6f, 0.7f));
    EXPECT_FLOAT_EQ(torus.material.ambient, 0.2f);
    EXPECT_FLOAT_EQ(torus.material.specular, 0.8f);
    EXPECT_FLOAT_EQ(torus.material.shininess, 16);
    EXPECT_EQ(torus.material.uvScale, glm::vec2(4, 2));
    EXPECT_FLOAT_EQ(torus.material.uvRotate, 30);
    EXPECT_EQ(torus.material.filter, "nearest");

    EXPECT_EQ(s.output.width, 640u);
    EXPECT_EQ(s.output.height, 480u);
    EXPECT_EQ(s.output.background, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(s.output.exposure, 1.5f);
}

TEST(SceneParse, RelativePathsResolveAgainstSceneFolder) {
    test::ScratchDir dir;
    std::string file = dir.write("scenes/sub/full.toml", fullScene);
    Scene s = loadScene(file, {});
    std::filesystem::path folder = std::filesystem::absolute(dir.path() / "scenes/sub");
    EXPECT_TRUE(s.baseDir.is_absolute());
    EXPECT_EQ(s.meshes[1].file, (folder / "models/teapot.obj").lexically_normal());
    EXPECT_TRUE(s.meshes[1].shape.empty());
    EXPECT_EQ(s.meshes[1].material.texture,
              (folder / "textures/wood.png").lexically_normal().string());
    // Built-in texture names are left alone.
    EXPECT_EQ(s.meshes[0].material.texture, "stripes");

    std::string up = dir.write("scenes/sub/up.toml", "[[mesh]]\nfile = \"../../a.obj\"\n"
                                                     "material.texture = \"/abs/img.png\"\n");
    Scene u = loadScene(up, {});
    EXPECT_EQ(u.meshes[0].file,
              (std::filesystem::absolute(dir.path()) / "a.obj").lexically_normal());
    EXPECT_EQ(u.meshes[0].material.texture, "/abs/img.png");
}

TEST(SceneParse, RelativeSceneArgumentGivesAbsolutePaths) {
    test::ScratchDir dir;
    dir.write("rel.toml", "[[mesh]]\nfile = \"m.obj\"\n");
    std::filesystem::path old = std::filesystem::current_path();
    std::filesystem::current_path(dir.path());
    Scene s = loadScene("rel.toml", {});
    std::filesystem::current_path(old);
    EXPECT_EQ(s.meshes[0].file,
              (std::filesystem::absolute(dir.path()) / "m.obj").lexically_normal());
}

// Built-ins need no files but the shared assets, and name those as "assets:" paths (the ones
// that do are loaded only when the assets are here; without them they fail naming the folder).
TEST(SceneBuiltin, AllLoadNeedingNoFilesButShared) {
    std::vector<std::string> names = builtinSceneNames();
    for (const char* required : {"default", "quad", "sphere", "parallax-wall", "relief-rockwall"})
        EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
    const std::filesystem::path assets = existingAssetsFolder();
    for (const std::string& name : names) {
        if (builtinSceneText(name).find(kAssetsPrefix) != std::string_view::npos &&
            assets.empty())
            continue;
        Scene s = loadScene(name, {});
        EXPECT_EQ(s.name, name);
        EXPECT_FALSE(s.meshes.empty()) << name;
        // Without the assets only the scenes that need none load: then nothing may come from them.
        const std::string shared =
            assets.empty() ? std::string(1, '\0')
                           : std::filesystem::absolute(assets).lexically_normal().string();
        for (const MeshInstance& m : s.meshes) {
            // A mesh file only from the shared assets (marble-bunny's UV-less bunny).
            EXPECT_TRUE(m.file.empty() || m.file.string().rfind(shared, 0) == 0)
                << name << ": " << m.file;
            const std::string& t = m.material.texture;
            EXPECT_TRUE(isBuiltinTexture(t) || t.rfind(shared, 0) == 0) << name << ": " << t;
        }
    }
}

TEST(SceneBuiltin, SharedPathsNeedTheirFolder) {
    const char* old = std::getenv("TEXEL_ASSETS");
    const std::string saved = old ? old : "";
    setenv("TEXEL_ASSETS", "/no/such/assets", 1);
    std::string msg = test::inputErrorOf([] { loadScene("relief-rockwall", {}); });
    if (old)
        setenv("TEXEL_ASSETS", saved.c_str(), 1);
    else
        unsetenv("TEXEL_ASSETS");
    EXPECT_NE(msg.find("builtin:relief-rockwall:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'assets:rockwall/"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no assets folder at '/no/such/assets' (set TEXEL_ASSETS"),
              std::string::npos)
        << msg;
}

TEST(SceneBuiltin, DefaultIsLitTexturedAndLooksDown) {
    Scene s = loadScene("default", {});
    EXPECT_EQ(s.output.width, 1280u);
    EXPECT_EQ(s.output.height, 720u);
    EXPECT_FALSE(s.lights.empty());
    EXPECT_GT(s.camera.position.y, s.camera.target.y);
    std::set<std::string> textures;
    for (const MeshInstance& m : s.meshes)
        textures.insert(m.material.texture);
    for (const char* t : {"checker", "uv-grid", "stripes"})
        EXPECT_TRUE(textures.count(t)) << t;
}

TEST(SceneBuiltin, QuadAndSphere) {
    Scene q = loadScene("quad", {});
    ASSERT_EQ(q.meshes.size(), 1u);
    EXPECT_EQ(q.meshes[0].shape, "plane");
    EXPECT_EQ(q.meshes[0].material.texture, "checker");
    // The plane's +Y normal must turn towards the camera on +Z.
    glm::vec4 n = q.meshes[0].transform() * glm::vec4(0, 1, 0, 0);
    EXPECT_GT(glm::dot(glm::normalize(glm::vec3(n)), glm::normalize(q.camera.position)), 0.99f);
    // Its corners (shapes.h: the plane is 2x2) land well inside the square view, not past it.
    const Camera& c = q.camera;
    glm::mat4 viewProj = glm::perspective(glm::radians(c.fov), 1.f, c.near, c.far) *
                         glm::lookAt(c.position, c.target, c.up) * q.meshes[0].transform();
    for (glm::vec4 corner : {glm::vec4(-1, 0, -1, 1), glm::vec4(1, 0, 1, 1)}) {
        glm::vec4 clip = viewProj * corner;
        EXPECT_GT(std::abs(clip.x / clip.w), 0.5f);
        EXPECT_LT(std::abs(clip.x / clip.w), 0.95f);
        EXPECT_LT(std::abs(clip.y / clip.w), 0.95f);
    }

    Scene s = loadScene("sphere", {});
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].shape, "sphere");
    EXPECT_EQ(s.meshes[0].material.texture, "white");
    EXPECT_LT(s.output.background.x, 0.1f);
}

TEST(SceneBuiltin, UnknownNameIsTreatedAsFile) {
    EXPECT_TRUE(builtinSceneText("nope").empty());
    EXPECT_FALSE(builtinSceneText("default").empty());
}

// docs/scene.md's "Built-in scenes" table has a row for every scene compiled in (scenes/*.toml),
// so a new scene cannot go undocumented, and the table lists no scene that does not exist.
TEST(SceneBuiltin, DocListsEveryBuiltInScene) {
    const std::string doc = test::sceneDocText();
    ASSERT_FALSE(doc.empty()) << "docs/scene.md not found (TEXEL_SOURCE_DIR)";
    const size_t start = doc.find("## Built-in scenes");
    ASSERT_NE(start, std::string::npos) << "no \"Built-in scenes\" section in docs/scene.md";
    const std::string section = doc.substr(start, doc.find("\n## ", start + 1) - start);
    const std::vector<std::string> names = builtinSceneNames();
    for (const std::string& name : names)
        EXPECT_NE(section.find("| `" + name + "` |"), std::string::npos)
            << "docs/scene.md's built-in scenes table has no row for " << name;
    std::istringstream lines(section);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("| `", 0) != 0) continue;
        const std::string name = line.substr(3, line.find('`', 3) - 3);
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end())
            << "docs/scene.md lists a built-in scene that does not exist: " << name;
    }
}

// The example in docs/scene.md must stay a valid scene.
TEST(SceneParse, DocumentedExampleLoads) {
    const std::string doc = test::sceneDocText();
    ASSERT_FALSE(doc.empty()) << "docs/scene.md not found (TEXEL_SOURCE_DIR)";
    size_t start = doc.find("```toml\n");
    ASSERT_NE(start, std::string::npos) << "no ```toml example in docs/scene.md";
    start += 8;
    size_t end = doc.find("```", start);
    ASSERT_NE(end, std::string::npos);
    test::ScratchDir dir;
    Scene s = loadScene(dir.write("example.toml", doc.substr(start, end - start)), {});
    EXPECT_FALSE(s.meshes.empty());
}

} // namespace
} // namespace texel
