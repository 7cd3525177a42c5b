// Live changes (FrameRenderer::apply): for every kind of change (value, specialization
// constant, image and derived image, technique) the frame after the change is byte-identical to
// a fresh FrameRenderer's frame of the changed scene (the scene loaded with the same --set
// options); a bad change is an InputError and leaves the frame as it was; no pipeline is
// created while a frame is built or recorded. Each case prints what the change cost.
#include "engine/core/error.h"
#include "engine/render/pipeline.h"
#include "engine/render/pipeline_count.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <fstream>

namespace texel::test {
namespace {

class LiveChanges : public GpuTest {};

// A forward floor, a sphere normal-mapped from a derived map, a relief tile with its quadtree,
// under a shadow-casting sun: every kind of change has something to act on. 96x96.
const char* kScene = R"(
[camera]
position = [0.0, 1.6, 2.6]
target = [0.0, 0.1, 0.0]
fov = 50
[[light]]
type = "directional"
direction = [-0.4, -1.0, -0.3]
shadow = true
shadow_map_size = 256
[[mesh]]
shape = "plane"
scale = [2.0, 1.0, 2.0]
[mesh.material]
texture = "checker"
uv_scale = [2.0, 2.0]
[[mesh]]
shape = "sphere"
translate = [-0.6, 0.4, 0.0]
scale = [0.35, 0.35, 0.35]
[mesh.material]
technique = "normal"
texture = "uv-grid"
height = "sine"
normal_map = "derived"
height_scale = 0.05
[[mesh]]
shape = "plane"
translate = [0.6, 0.2, 0.2]
scale = [0.4, 1.0, 0.4]
[mesh.material]
technique = "relief"
texture = "checker"
height = "box"
height_scale = 0.1
height_bias = -1.0
relief_accel = "quadtree"
[output]
width = 96
height = 96
)";

Scene baseScene(const std::vector<std::string>& overrides = {}) {
    return loadSceneText(kScene, "live_changes", testOutputDir(), overrides);
}

ImageData freshRender(Context& ctx, Allocator& allocator, const std::vector<std::string>& changes) {
    FrameRenderer fresh(ctx, allocator, baseScene(changes));
    return fresh.render().display;
}

// Applies `changes` to a renderer of the base scene that has drawn a frame, checks the next
// frame against a fresh renderer of the changed scene, byte for byte; returns what it cost.
ChangeResult expectSameAsFresh(Context& ctx, Allocator& allocator,
                               const std::vector<std::string>& changes) {
    FrameRenderer live(ctx, allocator, baseScene());
    const ImageData before = live.render().display;
    const ChangeResult result = live.apply(changes);
    const uint64_t pipelines = pipelinesCreated();
    const ImageData after = live.render().display;
    EXPECT_EQ(pipelinesCreated(), pipelines) << "a frame after the change created a pipeline";
    const ImageData fresh = freshRender(ctx, allocator, changes);
    EXPECT_EQ(after.bytes, fresh.bytes) << "the changed frame differs from a fresh renderer's";
    EXPECT_NE(after.bytes, before.bytes) << "the change changed nothing on screen";
    std::string keys;
    for (const std::string& k : result.plan.keys)
        keys += (keys.empty() ? "" : ", ") + k;
    std::printf("[ measured ] %s: kind %s, %llu pipelines, %u upload graphs, %.2f ms; "
                "identical to a fresh renderer: %s\n",
                keys.c_str(), changeKindName(result.plan.kind),
                (unsigned long long)result.pipelinesCreated, result.uploadGraphs,
                result.milliseconds, after.bytes == fresh.bytes ? "yes" : "no");
    return result;
}

TEST_F(LiveChanges, ValuesAreFreeAndMatchAFreshRenderer) {
    const ChangeResult r =
        expectSameAsFresh(ctx(), allocator(),
                          {"mesh.0.material.color=[1.0, 0.6, 0.3]", "material.ambient=0.3",
                           "mesh.2.material.uv_scale=[2.0, 2.0]", "light.0.intensity=0.8",
                           "output.exposure=1.3", "output.background=[0.2, 0.1, 0.0]",
                           "camera.fov=45", "mesh.0.translate=[0.0, -0.05, 0.0]"});
    EXPECT_EQ(r.plan.kind, ChangeKind::Value);
    EXPECT_EQ(r.pipelinesCreated, 0u);
    EXPECT_EQ(r.uploadGraphs, 0u);
}

TEST_F(LiveChanges, LightsRePlanTheShadowMaps) {
    // The fit and the map's size follow the light: values.
    const ChangeResult moved = expectSameAsFresh(
        ctx(), allocator(), {"light.0.direction=[-0.2,-1.0,-0.5]", "light.0.shadow_map_size=128"});
    EXPECT_EQ(moved.plan.kind, ChangeKind::Value);
    EXPECT_EQ(moved.pipelinesCreated, 0u);
    // A second light appended: the light count is a constant of lighting.glsl's loop
    // (FrameVariant::lights), so every lit pipeline is made again.
    const ChangeResult appended = expectSameAsFresh(
        ctx(), allocator(),
        {"light.1.type=point", "light.1.position=[1.0,2.0,1.0]", "light.1.intensity=0.5"});
    EXPECT_GE(appended.pipelinesCreated, 1u);
    EXPECT_EQ(appended.plan.kind, ChangeKind::Pipeline);
    // Shadows off: every lit pipeline loses lighting.glsl's PCF loop (FrameVariant::shadows).
    const ChangeResult off = expectSameAsFresh(ctx(), allocator(), {"light.0.shadow=false"});
    EXPECT_GE(off.pipelinesCreated, 1u);
    EXPECT_EQ(off.plan.kind, ChangeKind::Pipeline);
}

TEST_F(LiveChanges, ASpecializationConstantCreatesItsPipelineDuringTheChange) {
    const ChangeResult r =
        expectSameAsFresh(ctx(), allocator(), {"mesh.0.material.filter=nearest"});
    EXPECT_EQ(r.plan.kind, ChangeKind::Pipeline);
    EXPECT_GE(r.pipelinesCreated, 1u);
    EXPECT_EQ(r.uploadGraphs, 0u);
    const ChangeResult accel =
        expectSameAsFresh(ctx(), allocator(), {"mesh.2.material.relief_accel=none"});
    EXPECT_EQ(accel.plan.kind, ChangeKind::Pipeline);
    EXPECT_GE(accel.pipelinesCreated, 1u);
}

// A whole shininess is lighting.glsl's TEXEL_SHININESS (MaterialKey::shininess, its power by
// multiplies): a change to another whole number is a new pipeline, one to a fraction the pow
// path's (the exponent pushed); both equal a fresh renderer's frame.
TEST_F(LiveChanges, ShininessIsAPipelineVariantWhenWhole) {
    const ChangeResult whole =
        expectSameAsFresh(ctx(), allocator(), {"mesh.0.material.shininess=8"});
    EXPECT_EQ(whole.plan.kind, ChangeKind::Pipeline);
    EXPECT_GE(whole.pipelinesCreated, 1u);
    EXPECT_EQ(whole.uploadGraphs, 0u);
    const ChangeResult fraction =
        expectSameAsFresh(ctx(), allocator(), {"material.shininess=7.5"});
    EXPECT_EQ(fraction.plan.kind, ChangeKind::Pipeline);
    EXPECT_GE(fraction.pipelinesCreated, 1u);
}

// filter = anisotropic reads an image texture from linear RGBA16F, other filters from 8-bit sRGB
// (engine/render/color_texture_storage.h): a filter change into anisotropic uploads that copy.
TEST_F(LiveChanges, AnAnisotropicFilterUploadsItsHalfFloatTexture) {
    const ChangeResult r = expectSameAsFresh(
        ctx(), allocator(),
        {"mesh.1.material.texture=baked:uv-grid", "mesh.1.material.filter=anisotropic"});
    EXPECT_EQ(r.plan.kind, ChangeKind::Image);
    EXPECT_EQ(r.uploadGraphs, 1u);
}

TEST_F(LiveChanges, AnImageIsUploadedAndDerivedImagesAreDerivedAgain) {
    // The sphere's derived normal map from another height field; relief's quadtree too.
    const ChangeResult derived = expectSameAsFresh(
        ctx(), allocator(), {"mesh.1.material.height=dome", "mesh.2.material.height=sine"});
    EXPECT_EQ(derived.plan.kind, ChangeKind::Image);
    EXPECT_EQ(derived.uploadGraphs, 1u);
    // height_scale is a value, but the derived normal map's strength follows it.
    const ChangeResult strength =
        expectSameAsFresh(ctx(), allocator(), {"mesh.1.material.height_scale=0.1"});
    EXPECT_EQ(strength.plan.kind, ChangeKind::Image);
    EXPECT_EQ(strength.uploadGraphs, 1u);
    // A base texture that is an image (baked: no file needed).
    const ChangeResult texture =
        expectSameAsFresh(ctx(), allocator(), {"mesh.0.material.texture=baked:uv-grid"});
    EXPECT_EQ(texture.plan.kind, ChangeKind::Image);
    EXPECT_EQ(texture.uploadGraphs, 1u);
}

TEST_F(LiveChanges, ATechniqueChangeMovesOnlyThatMesh) {
    // To a technique the scene does not use yet (a new instance)...
    const ChangeResult created =
        expectSameAsFresh(ctx(), allocator(), {"mesh.0.material.technique=facets"});
    EXPECT_EQ(created.plan.kind, ChangeKind::Technique);
    EXPECT_EQ(created.plan.meshes, std::vector<uint32_t>{0});
    // ... and to one it uses (the forward instance goes, its only mesh gone).
    expectSameAsFresh(ctx(), allocator(), {"mesh.0.material.technique=normal"});
}

TEST_F(LiveChanges, DecalsFollowTheirMesh) {
    // detail-methods: detail polygons and a projected decal on mesh 1; its shading and its
    // place reach them as in a fresh renderer.
    const std::vector<std::string> small = {"output.width=96", "output.height=64"};
    for (const std::vector<std::string>& change : std::vector<std::vector<std::string>>{
             {"mesh.1.material.specular=0.6"}, {"mesh.1.translate=[-1.2,0.75,0.0]"}}) {
        FrameRenderer live(ctx(), allocator(), loadScene("detail-methods", small));
        const ImageData before = live.render().display;
        const ChangeResult r = live.apply(change);
        const ImageData after = live.render().display;
        std::vector<std::string> all = small;
        all.insert(all.end(), change.begin(), change.end());
        FrameRenderer fresh(ctx(), allocator(), loadScene("detail-methods", all));
        EXPECT_EQ(after.bytes, fresh.render().display.bytes) << change[0];
        EXPECT_NE(after.bytes, before.bytes) << change[0];
        std::printf("[ measured ] detail-methods %s: kind %s, %llu pipelines, %.2f ms\n",
                    change[0].c_str(), changeKindName(r.plan.kind),
                    (unsigned long long)r.pipelinesCreated, r.milliseconds);
    }
}

TEST_F(LiveChanges, ABadChangeIsAnInputErrorAndChangesNothing) {
    const std::filesystem::path garbage = testOutputDir() / "live_changes_garbage.png";
    std::filesystem::create_directories(testOutputDir());
    std::ofstream(garbage) << "not a png";
    FrameRenderer live(ctx(), allocator(), baseScene());
    const ImageData before = live.render().display;
    const std::vector<std::vector<std::string>> bad = {
        {"mesh.0.material.ambient=2"},                                  // the loader's range check
        {"mesh.0.material.height_scale=0.1"},                           // forward takes no height
        {"mesh.1.material.height=" + garbage.string()},                 // decoded only at upload
        {"mesh.0.material.color=[0.5, 0.5, 0.5]", "mesh.0.shape=cube"}, // not live; nothing applied
        {"mesh.3.shape=cube"},                                          // a new mesh
        // The parallax family's check (its view ray is followed in uv).
        {"mesh.0.material.technique=relief", "mesh.0.material.mapping=planar"},
    };
    for (const std::vector<std::string>& change : bad) {
        try {
            live.apply(change);
            ADD_FAILURE() << change.back() << " was accepted";
        } catch (const InputError& e) {
            std::printf("[ measured ] refused %s: %s\n", change.back().c_str(), e.what());
        }
        EXPECT_EQ(live.render().display.bytes, before.bytes) << change.back();
    }
}

TEST_F(LiveChanges, AMeshATechniquesPrepareRefusesIsTakenBack) {
    // bump needs the mesh's uv, which only the loaded OBJ can tell: its prepare() refuses the
    // mesh after the scene checks passed, and the renderer takes the scene before back.
    const std::filesystem::path obj = testOutputDir() / "live_changes_no_uv.obj";
    std::filesystem::create_directories(testOutputDir());
    std::ofstream(obj) << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";
    const std::string text = "[camera]\nposition = [0.0, 0.0, 3.0]\n[[mesh]]\nfile = \"" +
                             obj.string() +
                             "\"\n[mesh.material]\ncolor = [0.8, 0.4, 0.2]\n"
                             "[output]\nwidth = 64\nheight = 64\n";
    FrameRenderer live(ctx(), allocator(), loadSceneText(text, "no_uv", testOutputDir()));
    const ImageData before = live.render().display;
    try {
        live.apply({"mesh.0.material.technique=bump", "mesh.0.material.ambient=0.9"});
        ADD_FAILURE() << "bump was accepted for a mesh without uv";
    } catch (const InputError& e) {
        std::printf("[ measured ] refused by prepare(): %s\n", e.what());
    }
    EXPECT_EQ(live.render().display.bytes, before.bytes);
    EXPECT_EQ(live.gpuScene().scene().meshes[0].material.technique, "forward");
}

TEST_F(LiveChanges, NoPipelineIsCreatedWhileAFrameIsBuiltOrRecorded) {
    // The guard itself: a pipeline creation inside it is an Error naming where.
    {
        NoPipelineCreation guard("this test's frame");
        GraphicsPipelineDesc desc;
        desc.name = "missed variant";
        EXPECT_THROW(createGraphicsPipeline(ctx(), desc), Error);
    }
    // FrameRenderer builds (addFrame) and records (render) under it; a frame after every kind
    // of change creates nothing.
    FrameRenderer live(ctx(), allocator(), baseScene());
    for (const std::vector<std::string>& change :
         std::vector<std::vector<std::string>>{{"material.ambient=0.2"},
                                               {"mesh.0.material.mapping=planar"},
                                               {"mesh.1.material.height=box"},
                                               {"mesh.0.material.technique=facets"},
                                               {"light.0.shadow=false"}}) {
        live.apply(change);
        const uint64_t before = pipelinesCreated();
        live.render();
        EXPECT_EQ(pipelinesCreated(), before) << change[0];
    }
}

} // namespace
} // namespace texel::test

namespace texel::test {
namespace {

// Solid textures (engine/scene/solid_texture.h) change live like the rest: switching the floor
// to one creates its pipeline; a parameter of it is a value (MappingUniforms, rewritten in
// place); solid_eval = "baked" bakes its volume in an upload graph. Each frame equals a fresh
// renderer's of the same --set options.
TEST_F(LiveChanges, SolidTexturesChangeLive) {
    const ChangeResult wood =
        expectSameAsFresh(ctx(), allocator(), {"mesh.0.material.texture=wood"});
    EXPECT_GE(wood.pipelinesCreated, 1u);

    const std::vector<std::string> start = {"mesh.0.material.texture=wood"};
    auto changed = [&](const std::vector<std::string>& changes) {
        FrameRenderer live(ctx(), allocator(), baseScene(start));
        const ImageData before = live.render().display;
        const ChangeResult r = live.apply(changes);
        const ImageData after = live.render().display;
        std::vector<std::string> all = start;
        all.insert(all.end(), changes.begin(), changes.end());
        EXPECT_EQ(after.bytes, freshRender(ctx(), allocator(), all).bytes) << changes[0];
        EXPECT_NE(after.bytes, before.bytes) << changes[0];
        std::printf("[ measured ] %s: %s, %llu pipelines, %u upload graphs, %.1f ms\n",
                    changes[0].c_str(), changeKindName(r.plan.kind),
                    (unsigned long long)r.pipelinesCreated, r.uploadGraphs, r.milliseconds);
        return r;
    };
    const ChangeResult rings = changed({"mesh.0.material.wood_rings=3.0",
                                        "mesh.0.material.solid_rotate=[0.0, 0.0, 90.0]"});
    EXPECT_EQ(rings.plan.kind, ChangeKind::Value);
    EXPECT_EQ(rings.pipelinesCreated, 0u);
    EXPECT_EQ(rings.uploadGraphs, 0u);
    const ChangeResult baked =
        changed({"mesh.0.material.solid_eval=baked", "mesh.0.material.solid_resolution=16"});
    EXPECT_GE(baked.pipelinesCreated, 1u);
    EXPECT_EQ(baked.uploadGraphs, 1u);
}

} // namespace
} // namespace texel::test
