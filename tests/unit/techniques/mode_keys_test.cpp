// Keys that do nothing are input errors: a technique parameter set in a mode that does not read
// it (ParamDecl::readOnlyWhen), checked for every mode-dependent declaration of every technique
// from the declarations themselves; the decal and light keys of other modes; a scene-level
// technique that no mesh uses. Every built-in scene sets only keys its modes read.
#include "engine/core/error.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "passes/technique.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace texel {
namespace {

std::string inputErrorOf(const std::string& toml, const std::vector<std::string>& sets = {}) {
    try {
        Scene s = loadSceneText(toml, "test.toml", ".", sets);
        checkTechniques(s);
        checkTechniques(s); // again, as FrameRenderer does: the same verdict
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

const ParamDecl& declOf(const TechniqueInfo& t, const std::string& name) {
    for (const ParamDecl& d : t.params)
        if (d.name == name) return d;
    throw Error("no " + name);
}

// A valid value of `mode` (a parameter a condition names) under which the condition fails, as
// --set text; empty when there is none (the condition holds for every value).
std::string failingValue(const ParamDecl& mode, const ParamCondition& c) {
    if (c.imageFile) return {}; // the default, a built-in alternative, is not an image file
    // An image parameter's condition names its built-in alternatives (height = "solid").
    if (mode.type == ParamType::Choice || mode.type == ParamType::Image) {
        for (const std::string& choice : mode.choices)
            if (std::find(c.values.begin(), c.values.end(), choice) == c.values.end())
                return "\"" + choice + "\"";
        return {};
    }
    if (mode.type == ParamType::Bool) { // a flag's condition ("true"): the other value
        for (const char* v : {"false", "true"})
            if (std::find(c.values.begin(), c.values.end(), v) == c.values.end()) return v;
        return {};
    }
    // A number condition ("0"): the largest value is not it.
    return std::to_string(int(mode.max));
}

TEST(ModeKeys, EveryModeDependentParameterSetInAnotherModeIsAnError) {
    int checked = 0;
    for (const TechniqueInfo& t : techniques())
        for (const ParamDecl& d : t.params)
            for (const ParamCondition& c : d.readOnlyWhen) {
                const ParamDecl& mode = declOf(t, c.param);
                const std::string value = failingValue(mode, c);
                std::string set = "material." + d.name + "=";
                set += std::holds_alternative<std::string>(d.defaultValue)
                           ? "\"" + std::get<std::string>(d.defaultValue) + "\""
                       : std::holds_alternative<bool>(d.defaultValue)
                           ? (std::get<bool>(d.defaultValue) ? "true" : "false")
                           : std::to_string(std::get<double>(d.defaultValue));
                std::vector<std::string> sets = {"technique=\"" + t.name + "\"", set};
                if (!value.empty()) sets.push_back("material." + c.param + "=" + value);
                const std::string msg = inputErrorOf("[[mesh]]\nshape = \"plane\"\n", sets);
                SCOPED_TRACE(t.name + " " + d.name + " with " + c.param + " = " + value);
                EXPECT_NE(msg.find("'mesh.0.material." + d.name + "' does nothing here"),
                          std::string::npos)
                    << msg;
                EXPECT_NE(msg.find(", and " + c.param + " is "), std::string::npos) << msg;
                ++checked;
            }
    std::printf("[ checked  ] %d conditions of mode-dependent parameters\n", checked);
    EXPECT_GE(checked, 20);
}

TEST(ModeKeys, ModeDependentParameterInItsModeIsAccepted) {
    EXPECT_EQ(inputErrorOf("[[mesh]]\nshape = \"plane\"\n",
                           {"technique=\"displacement\"", "material.displacement_path=\"vertex\"",
                            "material.vertex_grid=64"}),
              "");
    EXPECT_EQ(inputErrorOf("[[mesh]]\nshape = \"plane\"\n",
                           {"technique=\"relief\"", "material.relief_accel=\"quadtree\"",
                            "material.relief_quadtree_steps=64"}),
              "");
}

TEST(ModeKeys, DecalKeysOfAnotherOutlineOrKind) {
    const std::string base = "[[mesh]]\nshape = \"plane\"\n[[decal]]\nmesh = 0\n";
    std::string msg = inputErrorOf(base + "outline = \"hull\"\noutline_threshold = 0.5\n");
    EXPECT_NE(msg.find("'decal.0.outline_threshold' does nothing here"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outline = 'traced'"), std::string::npos) << msg;
    msg = inputErrorOf(base + "outline_tolerance = 2\n"); // the default outline is hull
    EXPECT_NE(msg.find("'decal.0.outline_tolerance' does nothing here"), std::string::npos) << msg;
    msg = inputErrorOf(base + "kind = \"projected\"\noutline = \"quad\"\n");
    EXPECT_NE(msg.find("'decal.0.outline' does nothing here"), std::string::npos) << msg;
    EXPECT_NE(msg.find("kind = 'projected'"), std::string::npos) << msg;
    EXPECT_EQ(inputErrorOf(base + "outline = \"traced\"\noutline_tolerance = 2\n"), "");
}

TEST(ModeKeys, LightKeysOfAnotherType) {
    std::string msg = inputErrorOf("[[light]]\ntype = \"point\"\ndirection = [0, -1, 0]\n");
    EXPECT_NE(msg.find("'light.0.direction' does nothing here"), std::string::npos) << msg;
    msg = inputErrorOf("[[light]]\nposition = [0, 1, 0]\n");
    EXPECT_NE(msg.find("'light.0.position' does nothing here"), std::string::npos) << msg;
    msg = inputErrorOf("[[light]]\nshadow_map_size = 512\n");
    EXPECT_NE(msg.find("'light.0.shadow_map_size' does nothing here"), std::string::npos) << msg;
    EXPECT_EQ(inputErrorOf("[[light]]\nshadow = true\nshadow_map_size = 512\n"), "");
}

// A --set that switches the mode leaves the file's keys of the old mode unread: let through, as
// the file cannot be changed from the command line; the same key given by --set is still an
// error.
TEST(ModeKeys, AnOverrideThatSwitchesTheModeLetsTheFilesKeysThrough) {
    const std::string file = "[[mesh]]\nshape = \"plane\"\n[mesh.material]\n"
                             "technique = \"displacement\"\ntess_edge_pixels = 4.0\n";
    EXPECT_EQ(inputErrorOf(file, {"material.displacement_path=\"vertex\""}), "");
    EXPECT_NE(
        inputErrorOf(file, {"material.displacement_path=\"vertex\"", "material.tess_patches=8"})
            .find("'mesh.0.material.tess_patches' does nothing here"),
        std::string::npos);
    const std::string decal = "[[mesh]]\nshape = \"plane\"\n[[decal]]\nmesh = 0\n"
                              "outline = \"traced\"\noutline_tolerance = 2\n";
    EXPECT_EQ(inputErrorOf(decal, {"decal.0.outline=\"hull\""}), "");
    EXPECT_EQ(inputErrorOf(decal, {"decal.0.kind=\"projected\""}), "");
}

// The tessellation budget, from the scene before any device: a uniform level exactly, adaptive
// levels bounded by the largest level and by the frame.
TEST(ModeKeys, TessellationOverItsBudget) {
    const std::string plane = "[[mesh]]\nshape = \"plane\"\n";
    std::string msg =
        inputErrorOf(plane, {"technique=\"displacement\"", "material.tess_patches=256",
                             "material.tess_uniform_level=64"});
    EXPECT_NE(msg.find("'mesh.0.material.tess_uniform_level' 64 on 256x256 patches can generate "
                       "536870912 triangles per frame"),
              std::string::npos)
        << msg;
    msg = inputErrorOf(plane + "[output]\nwidth = 8192\nheight = 8192\n",
                       {"technique=\"displacement\"", "material.tess_patches=256",
                        "material.tess_edge_pixels=0.25"});
    EXPECT_NE(msg.find("over texel's budget of 16777216"), std::string::npos) << msg;
    EXPECT_EQ(inputErrorOf(plane, {"technique=\"displacement\"", "material.tess_uniform_level=64"}),
              "");
}

// The parallax family's budget, from the scene before any device: the frame's pixels times the
// method's steps and each light's shadow steps, plus the shadow casters' layers when the mesh
// casts its relief. Issue 25's worst case is every step count at its largest on a 16384^2 frame.
TEST(ModeKeys, ParallaxOverItsBudget) {
    const std::string plane = "[[mesh]]\nshape = \"plane\"\n[[light]]\ntype = \"directional\"\n";
    const std::string big = "[output]\nwidth = 16384\nheight = 16384\n";
    const std::vector<std::string> largest = {
        "technique=\"relief\"", "material.parallax_steps=256", "material.relief_refine=16",
        "material.parallax_shadow=\"hard\"", "material.parallax_shadow_steps=256"};
    std::string msg = inputErrorOf(plane + big, largest);
    std::printf("[ message  ] %s\n", msg.c_str());
    // 16384^2 x (256 + 16 + 256 x 1 light) = 141,733,920,768.
    EXPECT_NE(msg.find("'mesh.0.material.parallax_steps' 256 with relief_refine 16, "
                       "parallax_shadow_steps 256 x 1 lights at 16384x16384 can take "
                       "141733920768 height-field samples per frame, over texel's budget of "
                       "17179869184"),
              std::string::npos)
        << msg;
    // The same steps at 2560 x 1440 (1.95 G samples, 1.4 s measured) are within it, as are the
    // default steps at 16384^2 (pom: 32 layers, 8.6 G).
    EXPECT_EQ(inputErrorOf(plane + "[output]\nwidth = 2560\nheight = 1440\n", largest), "");
    EXPECT_EQ(inputErrorOf(plane + big, {"technique=\"pom\""}), "");
    msg = inputErrorOf(plane + big, {"technique=\"relief\"", "material.relief_accel=\"quadtree\"",
                                     "material.relief_quadtree_steps=1024"});
    EXPECT_NE(msg.find("'mesh.0.material.relief_quadtree_steps' 1024 at 16384x16384"),
              std::string::npos)
        << msg;
    // A relief that casts (depth-corrected) marches again in every shadow-map layer: a shadowed
    // point light at 8192 is 6 x 8192^2 texels, over the budget at 64 x 64 too.
    msg = inputErrorOf(
        "[[mesh]]\nshape = \"plane\"\n[[light]]\ntype = \"point\"\n"
        "position = [0, 2, 0]\nshadow = true\nshadow_map_size = 8192\n"
        "[output]\nwidth = 64\nheight = 64\n",
        {"technique=\"relief\"", "material.parallax_steps=256", "material.parallax_depth=true"});
    EXPECT_NE(msg.find("at 64x64 and in the shadow maps can take"), std::string::npos) << msg;
}

// A scene-level technique is checked even when no mesh uses it.
TEST(ModeKeys, SceneTechniqueWithoutMeshes) {
    const std::string msg = inputErrorOf("technique = \"nonesuch\"\n");
    EXPECT_NE(msg.find("'technique': unknown technique 'nonesuch'"), std::string::npos) << msg;
}

TEST(ModeKeys, EveryBuiltinSceneSetsOnlyKeysItsModesRead) {
    for (const std::string& name : builtinSceneNames()) {
        if (builtinSceneText(name).find("assets:") != std::string_view::npos) continue;
        Scene s = loadScene(name, {});
        EXPECT_NO_THROW(checkTechniques(s)) << name;
        // Checked again as FrameRenderer does: the defaults filled in are not keys the scene set.
        EXPECT_NO_THROW(checkTechniques(s)) << name << ", checked twice";
    }
}

} // namespace
} // namespace texel
