// The scene a live change gives (changedScene on a checked scene, FrameRenderer::apply's first
// step) is the scene a fresh load with the same --set options gives, for every built-in scene;
// planSceneChange classifies each key by its cost and refuses what cannot change live.
#include "engine/core/assets_folder.h"
#include "engine/core/error.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_paths.h"
#include "engine/scene/scene_write.h"
#include "passes/frame/scene_change.h"
#include "passes/technique.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

Scene checkedScene(const std::string& name, const std::vector<std::string>& overrides = {}) {
    Scene s = loadScene(name, overrides);
    checkTechniques(s);
    return s;
}

Scene changed(const Scene& scene, const std::vector<std::string>& overrides) {
    Scene s = changedScene(scene, overrides);
    checkTechniques(s);
    return s;
}

TEST(SceneChange, WritingACheckedSceneBackLosesNothing) {
    const bool haveAssets = !existingAssetsFolder().empty();
    for (const std::string& name : builtinSceneNames()) {
        // A scene naming the shared assets loads only where they are (SceneBuiltin says how).
        if (!haveAssets && builtinSceneText(name).find(kAssetsPrefix) != std::string_view::npos)
            continue;
        const Scene scene = checkedScene(name);
        EXPECT_EQ(sceneToToml(changed(scene, {})), sceneToToml(scene)) << name;
    }
}

TEST(SceneChange, AChangeGivesTheSceneAFreshLoadWithTheSameSetGives) {
    const std::vector<std::vector<std::string>> changes = {
        {"camera.fov=30"},
        {"material.ambient=0.5", "light.0.intensity=2"},
        {"technique=facets"}, // reaches every mesh that took the scene's technique
        {"mesh.0.material.technique=forward"},
        {"light.1.type=point", "light.1.position=[0,3,0]"}, // appends a light
        {"output.exposure=2", "output.background=[1,0,0]"},
    };
    int compared = 0;
    for (const std::string& name :
         {std::string("default"), std::string("compose"), std::string("normal")})
        for (const std::vector<std::string>& change : changes) {
            const Scene scene = checkedScene(name);
            Scene fresh;
            try {
                fresh = checkedScene(name, change);
            } catch (const InputError&) { // e.g. a technique that refuses one of the meshes
                EXPECT_THROW(changed(scene, change), InputError) << name << " " << change[0];
                continue;
            }
            EXPECT_EQ(sceneToToml(changed(scene, change)), sceneToToml(fresh))
                << name << " " << change[0];
            ++compared;
        }
    EXPECT_GE(compared, 15); // most changes apply to every one of the scenes
}

TEST(SceneChange, KeysAreClassifiedByTheirCost) {
    const Scene scene = checkedScene("compose");
    auto kind = [&](const std::vector<std::string>& change) {
        return planSceneChange(scene, changed(scene, change)).kind;
    };
    EXPECT_EQ(kind({}), ChangeKind::None);
    EXPECT_EQ(kind({"camera.fov=30"}), ChangeKind::Value);
    EXPECT_EQ(kind({"light.0.intensity=2"}), ChangeKind::Value);
    EXPECT_EQ(kind({"output.exposure=2"}), ChangeKind::Value);
    EXPECT_EQ(kind({"mesh.0.material.color=[1,0,0]"}), ChangeKind::Value);
    EXPECT_EQ(kind({"mesh.0.translate=[0,1,0]"}), ChangeKind::Value);
    EXPECT_EQ(kind({"mesh.0.material.mapping=planar"}), ChangeKind::Pipeline);
    EXPECT_EQ(kind({"mesh.0.material.texture=baked:checker"}), ChangeKind::Image);
    EXPECT_EQ(kind({"mesh.0.material.technique=facets"}), ChangeKind::Technique);
    // Technique parameters by their declaration (ParamDecl::change): steep's step count is a
    // specialization constant, its height scale a push constant, its height field an image.
    const Scene parallax = checkedScene("parallax-compare");
    ASSERT_EQ(parallax.meshes[2].material.technique, "steep");
    auto parallaxKind = [&](const std::string& change) {
        return planSceneChange(parallax, changed(parallax, {change})).kind;
    };
    EXPECT_EQ(parallaxKind("mesh.2.material.parallax_steps=12"), ChangeKind::Pipeline);
    EXPECT_EQ(parallaxKind("mesh.2.material.height_scale=0.05"), ChangeKind::Value);
    EXPECT_EQ(parallaxKind("mesh.2.material.height=dome"), ChangeKind::Image);
    const SceneChangePlan plan =
        planSceneChange(scene, changed(scene, {"mesh.1.material.color=[1,0,0]"}));
    EXPECT_EQ(plan.meshes, std::vector<uint32_t>{1});
    EXPECT_FALSE(plan.camera || plan.lights || plan.output || plan.transforms);
    // Colour and intensity leave the shadow plan; a direction or a shadow setting does not.
    EXPECT_FALSE(planSceneChange(scene, changed(scene, {"light.0.intensity=2"})).shadows);
    EXPECT_TRUE(planSceneChange(scene, changed(scene, {"light.0.direction=[0,-1,0.1]"})).shadows);
    EXPECT_TRUE(planSceneChange(scene, changed(scene, {"light.0.shadow_pcf=5"})).shadows);
}

TEST(SceneChange, WhatNeedsANewRendererIsRefused) {
    const Scene scene = checkedScene("compose");
    EXPECT_THROW(planSceneChange(scene, changed(scene, {"mesh.0.shape=torus"})), InputError);
    EXPECT_THROW(planSceneChange(scene, changed(scene, {"mesh.4.shape=cube"})), InputError);
}

// The environment is made once with the renderer (passes/envmap): a change of it is refused
// with one line, not dropped.
TEST(SceneChange, TheEnvironmentCannotChangeLive) {
    Scene scene;
    try {
        scene = checkedScene("envmap-sphere");
    } catch (const InputError& e) {
        GTEST_SKIP() << "needs ../shared/assets: " << e.what();
    }
    try {
        planSceneChange(scene, changed(scene, {"environment.rotation=90"}));
        ADD_FAILURE() << "an environment change was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("environment cannot change"), std::string::npos)
            << e.what();
    }
    // Other keys of such a scene still change live.
    EXPECT_NO_THROW(planSceneChange(scene, changed(scene, {"camera.fov=30"})));
}

} // namespace
} // namespace texel
