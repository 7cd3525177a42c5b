// The solid textures' parameters (engine/scene/solid_texture.h) are checked for every technique
// like its own: out of range is one InputError naming the key, a key the texture does not read
// is one too, and the parallax family (whose hit is a uv) refuses a solid texture.
#include "engine/core/error.h"
#include "engine/scene/scene_loader.h"
#include "passes/displacement/height_range.h"
#include "passes/technique.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

std::string errorOf(const std::string& material) {
    const std::string toml = "[[mesh]]\nshape = \"sphere\"\n[mesh.material]\n" + material;
    try {
        Scene s = loadSceneText(toml, "test.toml", ".");
        checkTechniques(s);
        checkTechniques(s); // again, as FrameRenderer does: the same verdict
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

void expectError(const std::string& material, const std::string& part) {
    const std::string e = errorOf(material);
    EXPECT_NE(e.find(part), std::string::npos) << "error: '" << e << "' should contain " << part;
}

TEST(SolidParams, EveryTechniqueTakesThem) {
    for (const char* technique : {"forward", "bump", "normal", "displacement"})
        EXPECT_EQ(errorOf(std::string("technique = \"") + technique +
                          "\"\ntexture = \"wood\"\nwood_rings = 3.0\nsolid_octaves = 6\n"
                          "solid_scale = [1.0, 2.0, 1.0]\n"),
                  "")
            << technique;
}

TEST(SolidParams, OutOfRangeNamesTheKey) {
    expectError("texture = \"fbm\"\nsolid_octaves = 0\n", "'mesh.0.material.solid_octaves'");
    expectError("texture = \"fbm\"\nsolid_octaves = 17\n", "'mesh.0.material.solid_octaves'");
    expectError("texture = \"fbm\"\nsolid_octaves = 2.5\n", "'mesh.0.material.solid_octaves'");
    expectError("texture = \"wood\"\nsolid_gain = 1.5\n", "'mesh.0.material.solid_gain'");
    expectError("texture = \"wood\"\nsolid_seed = -1\n", "'mesh.0.material.solid_seed'");
    expectError("texture = \"wood\"\nsolid_scale = [1.0, 0.0, 1.0]\n", "solid_scale");
    expectError("texture = \"wood\"\nsolid_eval = \"baked\"\nsolid_resolution = 512\n",
                "'mesh.0.material.solid_resolution'");
    expectError("texture = \"wood\"\nsolid_eval = \"cached\"\n", "'mesh.0.material.solid_eval'");
}

TEST(SolidParams, KeysTheTextureDoesNotReadAreErrors) {
    expectError("texture = \"marble\"\nwood_rings = 3.0\n",
                "'mesh.0.material.wood_rings' does nothing here");
    expectError("texture = \"wood\"\nmarble_frequency = 3.0\n",
                "'mesh.0.material.marble_frequency' does nothing here");
    expectError("texture = \"checker\"\nsolid_octaves = 3\n",
                "'mesh.0.material.solid_octaves' does nothing here");
    expectError("texture = \"fbm\"\nwood_grain = 0.5\n", "read only when texture is 'wood'");
    expectError("texture = \"fbm\"\nsolid_resolution = 32\n",
                "'mesh.0.material.solid_resolution' does nothing here");
}

TEST(SolidParams, SolidHeightNeedsAnAnalyticSolidTexture) {
    EXPECT_EQ(errorOf("technique = \"bump\"\ntexture = \"fbm\"\nheight = \"solid\"\n"), "");
    expectError("technique = \"bump\"\ntexture = \"checker\"\nheight = \"solid\"\n",
                "must be noise, fbm, turbulence, wood, marble, sines or spectral");
    expectError("technique = \"bump\"\ntexture = \"fbm\"\nheight = \"solid\"\n"
                "solid_eval = \"baked\"\n",
                "solid_eval 'analytic'");
    // Wood and marble are heights too, and displacement displaces by them.
    EXPECT_EQ(errorOf("technique = \"bump\"\ntexture = \"wood\"\nheight = \"solid\"\n"), "");
    EXPECT_EQ(errorOf("technique = \"displacement\"\ntexture = \"marble\"\nheight = \"solid\"\n"),
              "");
    expectError("technique = \"displacement\"\ntexture = \"fbm\"\nheight = \"solid\"\n"
                "solid_space = \"uv\"\n",
                "solid_space 'object'");
    // The normal technique and the parallax family read their height over uv: a solid height
    // is baked there from the texture's slice at (s, 0) (passes/procedural/procedural_height.h).
    expectError("technique = \"normal\"\ntexture = \"fbm\"\nheight = \"solid\"\n",
                "material.solid_space must be 'uv'");
    EXPECT_EQ(errorOf("technique = \"normal\"\ntexture = \"fbm\"\nheight = \"solid\"\n"
                      "solid_space = \"uv\"\n"),
              "");
    // The spectral field is an image: every technique's height.
    EXPECT_EQ(errorOf("technique = \"relief\"\ntexture = \"spectral\"\nheight = \"solid\"\n"), "");
}

// tess_error_bound on texture spectral's field: a height image like a file's, so both bounds
// are taken (range builds the min-max chain, samples does not); on any other height the key
// would do nothing and is an error naming it.
TEST(SolidParams, SpectralHeightTakesTessErrorBound) {
    const std::string spectral = "technique = \"displacement\"\ntexture = \"spectral\"\n"
                                 "height = \"solid\"\ntess_error_pixels = 1.0\n";
    for (const char* bound : {"samples", "range"}) {
        const std::string material = spectral + "tess_error_bound = \"" + bound + "\"\n";
        EXPECT_EQ(errorOf(material), "") << bound;
        Scene s = loadSceneText("[[mesh]]\nshape = \"sphere\"\n[mesh.material]\n" + material,
                                "test.toml", ".");
        checkTechniques(s);
        EXPECT_EQ(wantsHeightRange(s.meshes[0].material), std::string(bound) == "range") << bound;
    }
    expectError("technique = \"displacement\"\nheight = \"dome\"\ntess_error_pixels = 1.0\n"
                "tess_error_bound = \"samples\"\n",
                "'mesh.0': material.tess_error_bound does nothing here");
    expectError("technique = \"displacement\"\ntexture = \"fbm\"\nheight = \"solid\"\n"
                "tess_error_pixels = 1.0\ntess_error_bound = \"range\"\n",
                "material.tess_error_bound does nothing here");
}

// A baked volume's precision and mip chain are read only when it is baked, and checked.
TEST(SolidParams, BakedVolumeKeys) {
    EXPECT_EQ(errorOf("texture = \"fbm\"\nsolid_eval = \"baked\"\nsolid_precision = \"byte\"\n"
                      "solid_mips = false\n"),
              "");
    expectError("texture = \"fbm\"\nsolid_mips = false\n",
                "'mesh.0.material.solid_mips' does nothing here");
    expectError("texture = \"fbm\"\nsolid_eval = \"baked\"\nsolid_precision = \"float\"\n",
                "'mesh.0.material.solid_precision'");
}

// The parallax family reads the base texture at the hit's uv: a solid texture only as its 2D
// slice there (solid_space = "uv", analytic).
TEST(SolidParams, ParallaxFamilyTakesSolidTexturesAtUvOnly) {
    expectError("technique = \"pom\"\ntexture = \"marble\"\n",
                "must be a solid texture with solid_space 'uv'");
    EXPECT_EQ(errorOf("technique = \"pom\"\ntexture = \"marble\"\nsolid_space = \"uv\"\n"), "");
}

} // namespace
} // namespace texel
