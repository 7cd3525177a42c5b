// MaterialKey::grey (surface_material.glsl's MATERIAL_GREY) and forward's greyEmission: only a
// grey baked volume under a grey colour (and, for the emission, a grey emissive without a map)
// reads its colours as .rrr, which is then the same numbers; anything else keeps .rgb, so a
// colour edit on any other material stays a value.
#include "engine/scene/scene_loader.h"
#include "passes/forward/forward_material.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

Material materialOf(const std::string& material) {
    Scene s = loadSceneText("[[mesh]]\nshape = \"plane\"\n[mesh.material]\n" + material,
                            "test.toml", ".");
    checkTechniques(s);
    return s.meshes[0].material;
}

const char* kGreyBaked = "texture = \"fbm\"\nsolid_eval = \"baked\"\nsolid_resolution = 16\n";

TEST(GreyMaterialKey, OnlyAGreyVolumeUnderAGreyColour) {
    EXPECT_TRUE(MaterialKey::of(materialOf(kGreyBaked)).grey);
    EXPECT_TRUE(
        MaterialKey::of(materialOf(std::string(kGreyBaked) + "color = [0.5, 0.5, 0.5]\n")).grey);
    EXPECT_FALSE(
        MaterialKey::of(materialOf(std::string(kGreyBaked) + "color = [1.0, 0.5, 0.5]\n")).grey);
    // fbm per fragment, a coloured volume (wood), an image: their base colour is not one channel.
    EXPECT_FALSE(MaterialKey::of(materialOf("texture = \"fbm\"\n")).grey);
    EXPECT_FALSE(MaterialKey::of(materialOf("texture = \"wood\"\nsolid_eval = \"baked\"\n"
                                            "solid_resolution = 16\n"))
                     .grey);
    EXPECT_FALSE(MaterialKey::of(materialOf("texture = \"baked:uv-grid\"\n")).grey);
    // The key names it, so two pipelines that differ by it are told apart in a capture.
    EXPECT_NE(MaterialKey::of(materialOf(kGreyBaked)).name().find(" grey"), std::string::npos);
}

TEST(GreyMaterialKey, ForwardEmissionIsGreyOnlyOnAGreyMaterial) {
    EXPECT_TRUE(ForwardMaterial::of(materialOf(kGreyBaked)).key.greyEmission); // emissive 0
    EXPECT_TRUE(ForwardMaterial::of(materialOf(std::string(kGreyBaked) + "emissive = [0.2]\n"))
                    .key.greyEmission);
    EXPECT_FALSE(
        ForwardMaterial::of(materialOf(std::string(kGreyBaked) + "emissive = [0.2, 0.1, 0.0]\n"))
            .key.greyEmission);
    EXPECT_FALSE(
        ForwardMaterial::of(materialOf(std::string(kGreyBaked) + "color = [1.0, 0.5, 0.5]\n"))
            .key.greyEmission);
    EXPECT_FALSE(ForwardMaterial::of(materialOf("texture = \"baked:uv-grid\"\n")).key.greyEmission);
}

} // namespace
} // namespace texel
