// Default values of the scene structs and of a scene file that sets nothing.
#include "engine/scene/scene.h"
#include "engine/scene/scene_loader.h"
#include "scene_test_util.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

namespace texel {
namespace {

TEST(SceneDefaults, StructDefaults) {
    Scene s;
    EXPECT_EQ(s.technique, "forward");
    EXPECT_EQ(s.camera.position, glm::vec3(0, 1, 4));
    EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(s.camera.fov, 45);
    EXPECT_EQ(s.output.width, 1280u);
    EXPECT_EQ(s.output.height, 720u);
    Material m;
    EXPECT_EQ(m.texture, "checker");
    EXPECT_EQ(m.filter, "trilinear");
    EXPECT_EQ(m.uvScale, glm::vec2(1, 1));
    EXPECT_EQ(m.uvRotate, 0.0f);
    Light l;
    EXPECT_EQ(l.type, Light::Type::Directional);
}

TEST(SceneDefaults, EmptyFileGivesDefaults) {
    test::ScratchDir dir;
    std::string file = dir.write("empty.toml", "");
    Scene s = loadScene(file, {});
    EXPECT_EQ(s.name, "empty"); // falls back to the file stem
    EXPECT_EQ(s.technique, "forward");
    EXPECT_EQ(s.camera.position, Camera{}.position);
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.meshes.empty());
    EXPECT_EQ(s.output.width, 1280u);
    EXPECT_EQ(s.baseDir, std::filesystem::absolute(dir.path()).lexically_normal());
}

TEST(SceneDefaults, MeshWithOnlyShapeGetsDefaultMaterial) {
    test::ScratchDir dir;
    Scene s = loadScene(dir.write("s.toml", "[[mesh]]\nshape = \"cube\"\n"), {});
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].shape, "cube");
    EXPECT_TRUE(s.meshes[0].file.empty());
    EXPECT_EQ(s.meshes[0].material.texture, "checker");
    EXPECT_FLOAT_EQ(s.meshes[0].material.ambient, 0.1f);
    EXPECT_EQ(s.meshes[0].scale, glm::vec3(1));
}

TEST(SceneDefaults, TransformOrder) {
    MeshInstance m;
    EXPECT_EQ(m.transform(), glm::mat4(1.f));
    m.translate = {1, 2, 3};
    m.rotate = {90, 0, 90};
    m.scale = {2, 2, 2};
    // X first: +Y -> +Z under X by 90; Z by 90 leaves +Z alone. Then scale 2 and translate.
    glm::vec4 p = m.transform() * glm::vec4(0, 1, 0, 1);
    EXPECT_NEAR(p.x, 1, 1e-5);
    EXPECT_NEAR(p.y, 2, 1e-5);
    EXPECT_NEAR(p.z, 5, 1e-5);
    // +X: X rotation keeps it, Z by 90 turns it to +Y.
    glm::vec4 q = m.transform() * glm::vec4(1, 0, 0, 0);
    EXPECT_NEAR(q.x, 0, 1e-5);
    EXPECT_NEAR(q.y, 2, 1e-5);
    EXPECT_NEAR(q.z, 0, 1e-5);
}

TEST(SceneDefaults, BuiltinTextureNames) {
    const auto& names = builtinTextureNames();
    ASSERT_EQ(names.size(), 5u);
    for (const char* n : {"checker", "uv-grid", "stripes", "white", "grid"})
        EXPECT_TRUE(isBuiltinTexture(n)) << n;
    EXPECT_FALSE(isBuiltinTexture("wood.png"));
}

} // namespace
} // namespace texel
