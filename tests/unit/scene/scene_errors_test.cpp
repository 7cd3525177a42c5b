// Every way a scene can be wrong yields one InputError line naming the place and the key.
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

struct BadScene {
    const char* what;
    const char* text;
    int line;           // expected line in the message
    const char* key;    // expected full dotted key in the message
    const char* detail; // another fragment the message must contain
};

const BadScene badScenes[] = {
    {"unknown top-level key", "name = \"x\"\ntechnic = \"forward\"\n", 2, "'technic'",
     "known: name"},
    {"unknown camera key", "[camera]\nfvo = 40\n", 2, "'camera.fvo'", "known: position"},
    {"unknown material table", "[[mesh]]\nshape = \"cube\"\n[mesh.materal]\ntexture = \"x\"\n", 3,
     "'mesh.0.materal'", "unknown key"},
    // An unknown [mesh.material] key is a technique parameter until the mesh's technique says
    // otherwise: technique_params_test.cpp and tests/cli (MisspeltMaterialKey).
    {"unknown key in second light", "[[light]]\n[[light]]\nintensty = 2\n", 3, "'light.1.intensty'",
     "unknown key"},
    {"string for number", "[camera]\nfov = \"wide\"\n", 2, "'camera.fov'", "got string"},
    {"shadow not a boolean", "[[light]]\nshadow = 1\n", 2, "'light.0.shadow'", "true or false"},
    {"infinite number", "[[light]]\nintensity = inf\n", 2, "'light.0.intensity'",
     "must be a finite number, got inf"},
    {"nan in a vector", "[camera]\nposition = [0, nan, 4]\n", 2, "'camera.position'",
     "element 1 is nan"},
    {"overflows float", "[camera]\nfov = 1e300\n", 2, "'camera.fov'", "finite"},
    {"translate past the bound", "[[mesh]]\nshape = \"cube\"\ntranslate = [1e30, 0, 0]\n", 3,
     "'mesh.0.translate'", "element 0 is 1e+30 (beyond -1e9..1e9)"},
    {"number past the bound", "[camera]\nfar = -2e9\n", 2, "'camera.far'", "within -1e9..1e9"},
    // Integers beyond 2^53 have no exact double: toml++ hands back an empty optional for them.
    {"integer past 2^53", "[camera]\nfar = 9007199254740993\n", 2, "'camera.far'",
     "within -1e9..1e9"},
    {"integer past 2^53 in a vector", "[camera]\nposition = [0, -9223372036854775808, 4]\n", 2,
     "'camera.position'", "element 1"},
    {"even PCF kernel", "[[light]]\nshadow_pcf = 4\n", 2, "'light.0.shadow_pcf'", "odd"},
    {"tiny shadow map", "[[light]]\nshadow_map_size = 8\n", 2, "'light.0.shadow_map_size'",
     "between 16 and 8192"},
    {"negative bias", "[[light]]\nshadow_slope_bias = -1\n", 2, "'light.0.shadow_slope_bias'",
     "between 0 and 100"},
    {"empty mesh technique", "[[mesh]]\nshape = \"cube\"\n[mesh.material]\ntechnique = \"\"\n", 4,
     "'mesh.0.material.technique'", "must not be empty"},
    {"vector too short", "[camera]\n\nposition = [1, 2]\n", 3, "'camera.position'", "3 numbers"},
    {"vector with a string", "[output]\nbackground = [0, \"a\", 0]\n", 2, "'output.background'",
     "element 1"},
    {"number for string", "[[mesh]]\nshape = 3\n", 2, "'mesh.0.shape'", "must be a string"},
    {"float for integer", "[output]\nwidth = 256.5\n", 2, "'output.width'", "integer"},
    {"table for array of tables", "[light]\ntype = \"point\"\n", 1, "'light'", "array of tables"},
    {"fov too big", "[camera]\nfov = 180\n", 2, "'camera.fov'", "between 0 and 180"},
    {"fov zero", "[camera]\nfov = 0\n", 2, "'camera.fov'", "180"},
    {"far before near", "[camera]\nnear = 5\nfar = 1\n", 3, "'camera.far'", "greater than near"},
    {"width zero", "[output]\nwidth = 0\n", 2, "'output.width'", "between 1 and 16384"},
    {"height too big", "[output]\nheight = 16385\n", 2, "'output.height'", "16384"},
    {"zero scale", "[[mesh]]\nshape = \"cube\"\nscale = [1, 0, 1]\n", 3, "'mesh.0.scale'",
     "greater than 0"},
    {"negative scale", "[[mesh]]\nshape = \"cube\"\nscale = [-1, 1, 1]\n", 3, "'mesh.0.scale'",
     "greater than 0"},
    {"unknown light type", "[[light]]\ntype = \"spot\"\n", 2, "'light.0.type'",
     "directional, point"},
    {"unknown shape", "[[mesh]]\nshape = \"cone\"\n", 2, "'mesh.0.shape'", "plane, cube"},
    {"unknown filter", "[[mesh]]\nshape = \"cube\"\nmaterial.filter = \"fuzzy\"\n", 3,
     "'mesh.0.material.filter'", "trilinear"},
    {"infinite uv_rotate", "[[mesh]]\nshape = \"cube\"\nmaterial.uv_rotate = inf\n", 3,
     "'mesh.0.material.uv_rotate'", "finite"},
    {"negative intensity", "[[light]]\nintensity = -1\n", 2, "'light.0.intensity'", ">= 0"},
    {"mesh without shape or file", "\n[[mesh]]\ntranslate = [0, 0, 0]\n", 2, "'mesh.0'",
     "exactly one"},
    {"mesh with shape and file", "[[mesh]]\nshape = \"cube\"\nfile = \"a.obj\"\n", 1, "'mesh.0'",
     "both"},
    {"toml syntax error", "[camera]\nfov = 40\nposition = [1, 2\n", 3, "", ""},
};

TEST(SceneErrors, BadFilesNameFileLineAndKey) {
    test::ScratchDir dir;
    for (const BadScene& bad : badScenes) {
        SCOPED_TRACE(bad.what);
        std::string file = dir.write("bad.toml", bad.text);
        std::string msg = test::inputErrorOf([&] { loadScene(file, {}); });
        EXPECT_NE(msg.find(file + ":" + std::to_string(bad.line) + ": "), std::string::npos) << msg;
        EXPECT_NE(msg.find(bad.key), std::string::npos) << msg;
        EXPECT_NE(msg.find(bad.detail), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "message must be one line: " << msg;
    }
}

TEST(SceneErrors, MissingFileListsBuiltins) {
    std::string msg = test::inputErrorOf([] { loadScene("no/such/scene.toml", {}); });
    std::string names;
    for (const std::string& name : builtinSceneNames())
        names += (names.empty() ? "" : ", ") + name;
    EXPECT_EQ(msg, "no/such/scene.toml: no such scene file (built-in scenes: " + names + ")");
    EXPECT_NE(msg.find("bump-vs-displacement, compose, default"), std::string::npos) << msg;
}

struct BadOverride {
    const char* what;
    const char* set;
    const char* fragment; // besides "--set <set>"
};

const BadOverride badOverrides[] = {
    {"no equals sign", "camerafov", "KEY=VALUE"},
    {"empty key", "=3", "KEY=VALUE"},
    {"empty segment", "camera..fov=3", "empty key"},
    {"wrong type", "camera.fov=abc", "'camera.fov' must be a number, got string"},
    {"out of range", "output.width=0", "'output.width' must be between 1"},
    {"unknown key", "camera.fvo=40", "unknown key 'camera.fvo'"},
    {"unknown table", "cam.fov=40", "unknown key 'cam'"},
    {"index past end", "light.5.intensity=2", "past the end"},
    {"index not a number", "light.x.intensity=2", "expected an index"},
    {"brackets", "light[0].intensity=2", "light.0.intensity"},
    {"into a number", "camera.fov.x=1", "'camera.fov' is a value of type integer"},
    {"material without key", "material=3", "needs a key"},
    {"vector wrong length", "camera.position=[0,1]", "'camera.position' must be an array of 3"},
};

TEST(SceneErrors, BadOverridesNameTheOverride) {
    test::ScratchDir dir;
    std::string file =
        dir.write("ok.toml", "[camera]\nfov = 40\n[[light]]\n[[mesh]]\nshape = \"cube\"\n");
    for (const BadOverride& bad : badOverrides) {
        SCOPED_TRACE(bad.what);
        std::string msg = test::inputErrorOf([&] { loadScene(file, {bad.set}); });
        EXPECT_EQ(msg.rfind(std::string("--set ") + bad.set + ": ", 0), 0u) << msg;
        EXPECT_NE(msg.find(bad.fragment), std::string::npos) << msg;
    }
}

TEST(SceneErrors, BuiltinSceneErrorsNameTheBuiltin) {
    std::string msg = test::inputErrorOf([] { loadScene("quad", {"camera.fov=200"}); });
    EXPECT_EQ(msg.rfind("--set camera.fov=200: 'camera.fov'", 0), 0u) << msg;
}

} // namespace
} // namespace texel
