// Blended techniques may cast shadows (Technique::castsShadows), with their own caster
// (recordsOwnShadow): fur's shells will. A test technique is the displacement technique drawn in
// the blended stage. Against the same scene drawn by the opaque displacement technique:
//  - casting, it gives the same picture (its own caster's displaced shadow on the floor, its
//    surface after the opaque floor — depth-tested, so the order does not show);
//  - not casting, the floor under it is lit: the shadow seen above is the caster's.
#include "engine/scene/scene_loader.h"
#include "passes/displacement/displacement_technique.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/shadowed_floor_scene.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class BlendedDisplacement : public DisplacementTechnique {
  public:
    BlendedDisplacement(Context& ctx, SamplerCache& samplers, bool casts)
        : DisplacementTechnique(ctx, samplers), casts_(casts) {}
    bool blended() const override { return true; }
    bool castsShadows() const override { return casts_; }

  private:
    bool casts_;
};

void registerTestTechniques() {
    static const bool once = [] {
        for (bool casts : {true, false})
            registerTechnique(
                {casts ? "test-blended-caster" : "test-blended-no-caster",
                 "tests only: the displacement technique in the blended stage",
                 displacementParams(),
                 [casts](Context& ctx, SamplerCache& samplers) -> std::unique_ptr<Technique> {
                     return std::make_unique<BlendedDisplacement>(ctx, samplers, casts);
                 },
                 {}});
        return true;
    }();
    (void)once;
}

class BlendedCasters : public GpuTest {};

std::string sceneWith(const std::string& technique) {
    ShadowedFloorScene scene;
    scene.camera = "position = [0.0, 4.0, 4.0]\ntarget = [0.0, 0.0, 0.0]\nfov = 45";
    scene.light = "type = \"directional\"\ndirection = [-0.3, -1.0, -0.2]\nshadow = true\n"
                  "shadow_map_size = 512";
    scene.sphereHeight = 1.2, scene.sphereRadius = 0.7;
    scene.material = "technique = \"" + technique + "\"\nheight_scale = 0.15";
    return shadowedFloorScene(scene);
}

// Pixels darker than half the brightest (background, unlit sides and the floor's shadow).
uint32_t darkPixels(const ImageData& hdr) {
    double brightest = 0.0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x)
            brightest = std::max(brightest, hdrTexel(hdr, x, y).g);
    uint32_t dark = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x)
            dark += hdrTexel(hdr, x, y).g < 0.5 * brightest;
    return dark;
}

TEST_F(BlendedCasters, ABlendedTechniquesOwnCasterIsInTheShadowMap) {
    registerTestTechniques();
    const auto render = [&](const std::string& technique) {
        return renderHdr(
            ctx(), allocator(),
            loadSceneText(sceneWith(technique), "blended_" + technique, testOutputDir()));
    };
    const ImageData opaque = render("displacement");
    const ImageData blended = render("test-blended-caster");
    const ImageData noCaster = render("test-blended-no-caster");
    const uint32_t dOpaque = darkPixels(opaque), dBlended = darkPixels(blended),
                   dNone = darkPixels(noCaster);
    std::printf("  dark pixels: opaque displacement %u, blended caster %u, blended non-caster %u\n",
                dOpaque, dBlended, dNone);
    EXPECT_EQ(blended.bytes, opaque.bytes);
    // The background and the sphere's far side are dark in all three: the shadow is the rest.
    EXPECT_GT(dOpaque, dNone + 300u);
}

} // namespace
} // namespace texel::test
