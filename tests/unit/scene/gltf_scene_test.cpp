// glTF [[mesh]] entries in the scene loader: one instance per drawn primitive with the file's
// material under the scene's keys, the entry keeping its index, and camera.gltf. On Debian's
// assimp-testmodels (skipped without them).
#include "engine/core/error.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/model_images.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_write.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace texel {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models/glTF2";

#define SKIP_WITHOUT_MODELS()                                                                      \
    if (!std::filesystem::is_directory(kModels))                                                   \
    GTEST_SKIP() << kModels.string()                                                               \
                 << " is absent: install Debian's assimp-testmodels (tools/texel.sh does)"

std::string refusal(const std::string& model, const std::vector<std::string>& overrides) {
    try {
        loadScene((kModels / model).string(), overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(GltfScene, EnginePrimitivesFollowTheSceneFilesEntries) {
    SKIP_WITHOUT_MODELS();
    const std::string engine =
        (kModels / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb").string();
    const Scene scene = loadSceneText("[[mesh]]\nfile = \"" + engine +
                                          "\"\n[[mesh]]\nshape = \"plane\"\n[mesh.material]\n"
                                          "color = [0.5, 0.5, 0.5]\n",
                                      "t", "/");
    // The plane keeps index 1; the engine's first primitive is mesh 0, the others follow.
    ASSERT_GT(scene.meshes.size(), 3u);
    EXPECT_NE(scene.meshes[0].model, nullptr);
    EXPECT_EQ(scene.meshes[1].shape, "plane");
    EXPECT_EQ(scene.meshes[1].material.color, glm::vec3(0.5f));
    for (size_t i = 2; i < scene.meshes.size(); ++i)
        EXPECT_EQ(scene.meshes[i].model, scene.meshes[0].model) << "one model, loaded once";
    EXPECT_EQ(scene.meshes.size(), 1 + scene.meshes[0].model->draws.size());
}

TEST(GltfScene, SceneKeysOverrideTheFilesMaterial) {
    SKIP_WITHOUT_MODELS();
    const std::string box = (kModels / "BoxTextured-glTF-Binary/BoxTextured.glb").string();
    const Scene file = loadScene(box, {});
    ASSERT_EQ(file.meshes.size(), 1u);
    EXPECT_TRUE(isModelImageName(file.meshes[0].material.texture))
        << file.meshes[0].material.texture;
    const Scene over = loadScene(
        box, {"material.texture=uv-grid", "material.technique=relief", "material.height=dome"});
    EXPECT_EQ(over.meshes[0].material.texture, "uv-grid");
    EXPECT_EQ(over.meshes[0].material.technique, "relief");
    EXPECT_NE(over.meshes[0].material.params.values().count("height"), 0u);
}

TEST(GltfScene, CameraGltfErrors) {
    SKIP_WITHOUT_MODELS();
    EXPECT_NE(refusal("cameras/Cameras.gltf", {"camera.gltf=1"}).find("orthographic"),
              std::string::npos);
    EXPECT_NE(refusal("cameras/Cameras.gltf", {"camera.gltf=7"}).find("has 2 cameras"),
              std::string::npos);
    EXPECT_NE(
        refusal("BoxTextured-glTF-Binary/BoxTextured.glb", {"camera.gltf=0"}).find("'camera.gltf'"),
        std::string::npos);
    try {
        loadSceneText("[camera]\ngltf = 0\n[[mesh]]\nshape = \"cube\"\n", "t.toml", "/");
        FAIL() << "camera.gltf without a glTF mesh loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("needs a [[mesh]] of a glTF file"), std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// A live change re-reads the scene from sceneToToml: a glTF scene must come back as the same
// instances (one per draw, not the whole file again per instance), with the file's textures.
TEST(GltfScene, LiveChangeRoundTripKeepsEveryPrimitiveOnce) {
    SKIP_WITHOUT_MODELS();
    const Scene before =
        loadScene((kModels / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb").string(), {});
    const Scene after = changedScene(before, {"material.ambient=0.5"});
    ASSERT_EQ(after.meshes.size(), before.meshes.size());
    for (size_t i = 0; i < before.meshes.size(); ++i) {
        EXPECT_EQ(after.meshes[i].modelDraw, before.meshes[i].modelDraw) << i;
        EXPECT_EQ(after.meshes[i].material.texture, before.meshes[i].material.texture) << i;
        EXPECT_EQ(after.meshes[i].transform(), before.meshes[i].transform()) << i;
        EXPECT_EQ(after.meshes[i].material.ambient, 0.5f);
    }
    const std::string box = (kModels / "BoxTextured-glTF-Binary/BoxTextured.glb").string();
    const Scene textured = loadScene(box, {"material.technique=normal"});
    const Scene again = changedScene(textured, {"material.specular=0.5"});
    ASSERT_EQ(again.meshes.size(), 1u);
    EXPECT_TRUE(isModelImageName(again.meshes[0].material.texture))
        << again.meshes[0].material.texture;
}

// A model image's name carries the glTF sampler's wrap modes and the normal scale, in either
// order; anything else after the image number is not a model image name.
TEST(ModelImageNames, WrapAndNormalScaleRoundTrip) {
    const ModelImageName name{"/models/m.glb", 3, 0.5f, kGlMirroredRepeat, kGlClampToEdge};
    const std::string text = modelImageName(name);
    EXPECT_EQ(text, "gltf:/models/m.glb#image=3&normal_scale=0.5&wrap=33648,33071");
    const std::optional<ModelImageName> back = parseModelImageName(text);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->image, 3);
    EXPECT_EQ(back->normalScale, 0.5f);
    EXPECT_EQ(back->wrapS, kGlMirroredRepeat);
    EXPECT_EQ(back->wrapT, kGlClampToEdge);
    EXPECT_EQ(modelImageName({"/models/m.glb", 3}), "gltf:/models/m.glb#image=3");
    const std::optional<ModelImageName> swapped =
        parseModelImageName("gltf:/models/m.glb#image=3&wrap=10497,33648&normal_scale=2");
    ASSERT_TRUE(swapped);
    EXPECT_EQ(swapped->wrapT, kGlMirroredRepeat);
    EXPECT_EQ(swapped->normalScale, 2.0f);
    for (const char* bad :
         {"gltf:/m.glb#image=3&wrap=1,2", "gltf:/m.glb#image=3&wrap=10497",
          "gltf:/m.glb#image=3&wrap=10497,10497&wrap=10497,10497", "gltf:/m.glb#image=3&other=1"})
        EXPECT_FALSE(parseModelImageName(bad)) << bad;
}

} // namespace
} // namespace texel
