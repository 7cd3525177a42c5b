// The solid textures' parameters (engine/scene/solid_texture.h) are checked for every technique
// like its own: out of range is one InputError naming the key, a key the texture does not read
// is one too, and the parallax family (whose hit is a uv) refuses a solid texture.
#include "engine/core/error.h"
#include "engine/scene/scene_loader.h"
#include "passes/displacement/height_range.h"
#include "passes/parallax/height_max.h"
#include "passes/technique.h"
#include "tests/unit/scene/scene_test_util.h"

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

// Wood's colours are sRGB codes, one (a grey) or three; its grain's frequency and stretch are
// numbers; all of them wood's only.
TEST(SolidParams, WoodColoursAndGrainAreCheckedKeys) {
    const std::string wood = "texture = \"wood\"\n";
    EXPECT_EQ(errorOf(wood + "wood_light = [250, 200, 150]\nwood_dark = [40]\n"
                             "wood_grain_frequency = 20\nwood_grain_stretch = 4\n"),
              "");
    expectError(wood + "wood_light = [250, 200]\n",
                "'mesh.0.material.wood_light' must be one number (a grey) or three");
    expectError(wood + "wood_dark = [10, 300, 10]\n", "'mesh.0.material.wood_dark'");
    expectError(wood + "wood_dark = [1, 2, 3, 4]\n", "'mesh.0.material.wood_dark'");
    expectError(wood + "wood_grain_stretch = 0\n", "'mesh.0.material.wood_grain_stretch'");
    expectError("texture = \"marble\"\nwood_light = [1, 2, 3]\n",
                "read only when texture is 'wood'");
}

TEST(SolidParams, SolidHeightNeedsAnAnalyticSolidTexture) {
    EXPECT_EQ(errorOf("technique = \"bump\"\ntexture = \"fbm\"\nheight = \"solid\"\n"), "");
    expectError("technique = \"bump\"\ntexture = \"checker\"\nheight = \"solid\"\n",
                "must be noise, noise2d, value-noise, fbm, turbulence, wood, marble, sines, spectral or "
                "spectral3d");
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
    // The 3D field is a baked volume, a height for every technique: bump, embm and displacement
    // read it at the object point (central differences), normal and the parallax family bake
    // its slice over uv (solid_space uv, as for a function) or its value at the object point.
    const std::string volume =
        "texture = \"spectral3d\"\nheight = \"solid\"\nsolid_eval = \"baked\"\n";
    for (const char* t : {"bump", "embm", "displacement"}) {
        EXPECT_EQ(errorOf("technique = \"" + std::string(t) + "\"\n" + volume), "") << t;
        expectError("technique = \"" + std::string(t) + "\"\n" + volume + "solid_space = \"uv\"\n",
                    "with texture 'spectral3d' needs solid_space 'object'");
    }
    EXPECT_EQ(errorOf("technique = \"normal\"\n" + volume + "solid_space = \"uv\"\n"), "");
    EXPECT_EQ(errorOf("technique = \"relief\"\n" + volume + "height_space = \"object\"\n"), "");
    expectError("technique = \"normal\"\n" + volume, "material.solid_space must be 'uv'");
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

// parallax_map says how a height image file stores its field (height, or Policarpo's depth). A
// height texel bakes itself is stored as height whatever the key would say: texture spectral's
// field (an image like a file's, unlike tess_error_bound's case above the key does not tune how
// it is read) and a baked solid slice both refuse it, naming it, rather than turn the field
// inside out. Only a file takes it.
TEST(SolidParams, SpectralHeightRefusesParallaxMap) {
    const test::ScratchDir dir;
    dir.write("relief.png", "x"); // the scene checks that it exists; nothing here decodes it
    for (const char* technique : {"parallax", "steep", "pom", "relief"}) {
        const std::string t = std::string("technique = \"") + technique + "\"\n";
        EXPECT_EQ(errorOf(t + "texture = \"spectral\"\nheight = \"solid\"\n"), "") << technique;
        for (const char* stored : {"height", "depth"}) {
            const std::string key = std::string("parallax_map = \"") + stored + "\"\n";
            expectError(t + "texture = \"spectral\"\nheight = \"solid\"\n" + key,
                        "'mesh.0.material.parallax_map' does nothing here");
            expectError(t + "texture = \"fbm\"\nsolid_space = \"uv\"\nheight = \"solid\"\n" + key,
                        "reads it only when height is an image file, and height is 'solid'");
            EXPECT_NO_THROW({
                Scene s = loadSceneText("[[mesh]]\nshape = \"plane\"\n[mesh.material]\n" + t +
                                            "height = \"relief.png\"\n" + key,
                                        "test.toml", dir.path());
                checkTechniques(s);
            }) << technique << " " << stored;
        }
    }
}

// A --set that switches height from the file to texture spectral's field lets the file's
// parallax_map through unread (the file cannot be changed from the command line), so it must
// stay unread: the baked field is drawn as height, not turned inside out by the shader's
// DEPTH_MAP or the max chain's (heightStoresDepth). It used to be read.
TEST(SolidParams, ASwitchToASpectralHeightLeavesTheFilesParallaxMapUnread) {
    const test::ScratchDir dir;
    dir.write("relief.png", "x");
    const std::string file = "[[mesh]]\nshape = \"plane\"\n[mesh.material]\ntechnique = "
                             "\"relief\"\nrelief_accel = \"quadtree\"\nheight = "
                             "\"relief.png\"\nparallax_map = \"depth\"\n";
    Scene asWritten = loadSceneText(file, "test.toml", dir.path());
    checkTechniques(asWritten);
    EXPECT_TRUE(heightStoresDepth(asWritten.meshes[0].material));
    for (const char* texture : {"spectral", "fbm"}) {
        std::vector<std::string> sets = {"material.height=\"solid\"",
                                         std::string("material.texture=\"") + texture + "\""};
        if (std::string(texture) == "fbm") sets.push_back("material.solid_space=\"uv\"");
        Scene switched = loadSceneText(file, "test.toml", dir.path(), sets);
        ASSERT_NO_THROW(checkTechniques(switched)) << texture;
        // The value is still the file's (what the shader's key and the max chain read before).
        EXPECT_EQ(switched.meshes[0].material.params.choice("parallax_map"), "depth");
        EXPECT_FALSE(heightStoresDepth(switched.meshes[0].material)) << texture;
    }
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

// The parallax family reads a solid texture at the hit's object point (or, solid_space = "uv",
// its 2D slice at the hit's s), analytic or baked, a sweep too; the mapping stays uv.
TEST(SolidParams, ParallaxFamilyTakesSolidTexturesAtTheHit) {
    for (const char* extra : {"", "solid_space = \"uv\"\n", "solid_eval = \"baked\"\n"})
        EXPECT_EQ(errorOf("technique = \"pom\"\ntexture = \"marble\"\n" + std::string(extra)), "")
            << extra;
    EXPECT_EQ(errorOf("technique = \"relief\"\ntexture = \"sweep\"\n"), "");
    expectError("technique = \"pom\"\ntexture = \"checker\"\nmapping = \"planar\"\n",
                "material.mapping must be 'uv'");
}

} // namespace
} // namespace texel
