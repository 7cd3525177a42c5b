// The scene's [environment] table: its keys as declared (and as docs/scene.md lists them), the
// three face namings of faces_from, and one InputError line for each way it can be wrong.
#include "engine/scene/scene_loader.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

using test::inputErrorOf;
using test::ScratchDir;

Scene load(const ScratchDir& dir, const std::string& text) {
    return loadSceneText(text, "env.toml", dir.path());
}

TEST(Environment, DocListsEveryKeyAsDeclared) {
    const std::string doc = test::sceneDocText();
    ASSERT_FALSE(doc.empty()) << "docs/scene.md not found (TEXEL_SOURCE_DIR)";
    for (const EnvironmentKey& k : environmentKeys()) {
        const std::string row =
            "| `" + k.key + "` | " + k.type + " | " + k.defaultValue + " | " + k.doc + " |";
        EXPECT_NE(doc.find(row), std::string::npos) << "docs/scene.md should have\n" << row;
    }
}

TEST(Environment, AbsentByDefault) {
    ScratchDir dir;
    EXPECT_FALSE(load(dir, "").environment.present());
}

TEST(Environment, FileAndValues) {
    ScratchDir dir;
    dir.write("sky.exr", "x");
    const Scene s = load(dir, "[environment]\nfile = \"sky.exr\"\nrotation = 90\nintensity = 2\n"
                              "background = false\n");
    EXPECT_EQ(s.environment.source, Environment::Source::File);
    EXPECT_EQ(s.environment.file, dir.path() / "sky.exr");
    EXPECT_EQ(s.environment.rotation, 90.0f);
    EXPECT_EQ(s.environment.intensity, 2.0f);
    EXPECT_FALSE(s.environment.background);
}

TEST(Environment, FacesFromAcceptsEachNaming) {
    for (const CubeFaceNaming& naming : cubeFaceNamings()) {
        ScratchDir dir;
        for (const std::string& suffix : naming.suffixes)
            dir.write("sky/box_" + suffix + ".png", "x");
        const Scene s = load(dir, "[environment]\nfaces_from = \"sky/box_\"\n");
        ASSERT_EQ(s.environment.source, Environment::Source::Faces);
        for (size_t f = 0; f < 6; ++f)
            EXPECT_EQ(s.environment.faces[f],
                      dir.path() / ("sky/box_" + naming.suffixes[f] + ".png"));
        EXPECT_EQ(s.environment.faceTurns, naming.turns);
    }
}

TEST(Environment, IrrlichtNamesFrontAsMinusZ) {
    ScratchDir dir;
    for (const char* suffix : {"up", "dn", "lf", "rt", "ft", "bk"})
        dir.write(std::string("irr_") + suffix + ".jpg", "x");
    const Scene s = load(dir, "[environment]\nfaces_from = \"irr_\"\n");
    EXPECT_EQ(s.environment.faces[size_t(CubeFace::NegZ)].filename(), "irr_ft.jpg");
    EXPECT_EQ(s.environment.faces[size_t(CubeFace::PosZ)].filename(), "irr_bk.jpg");
    EXPECT_EQ(s.environment.faces[size_t(CubeFace::PosX)].filename(), "irr_rt.jpg");
    EXPECT_EQ(s.environment.faceTurns[size_t(CubeFace::PosY)], 1); // up: its top towards +x
    EXPECT_EQ(s.environment.faceTurns[size_t(CubeFace::NegY)], 3);
}

TEST(Environment, MissingFaceNamesIt) {
    ScratchDir dir;
    for (const char* suffix : {"posx", "negx", "posy", "negy", "posz"})
        dir.write(std::string("c_") + suffix + ".png", "x");
    const std::string e = inputErrorOf([&] { load(dir, "[environment]\nfaces_from = \"c_\"\n"); });
    EXPECT_NE(e.find("'environment.faces_from'"), std::string::npos) << e;
    EXPECT_NE(e.find("c_negz.*"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(Environment, MissingFileInFacesNamesIt) {
    ScratchDir dir;
    for (const char* f : {"a", "b", "c", "d", "e"})
        dir.write(std::string(f) + ".png", "x");
    const std::string e = inputErrorOf([&] {
        load(dir, "[environment]\nfaces = [\"a.png\", \"b.png\", \"c.png\", \"d.png\", \"e.png\", "
                  "\"f.png\"]\n");
    });
    EXPECT_NE(e.find("f.png': no such file"), std::string::npos) << e;
}

TEST(Environment, BadTables) {
    ScratchDir dir;
    dir.write("sky.exr", "x");
    struct Bad {
        const char* text;
        const char* fragment;
    } bad[] = {
        {"[environment]\nrotation = 3\n", "needs one of 'file', 'faces' or 'faces_from'"},
        {"[environment]\nfile = \"sky.exr\"\nfaces_from = \"x\"\n", "more than one"},
        {"[environment]\nfile = \"none.exr\"\n", "none.exr': no such file"},
        {"[environment]\nfile = \"sky.exr\"\nintensity = -1\n", "'environment.intensity'"},
        {"[environment]\nfile = \"sky.exr\"\nbackground = 1\n", "true or false"},
        {"[environment]\nfaces = [\"sky.exr\"]\n", "six image paths"},
        {"[environment]\nfile = \"sky.exr\"\nrotate = 1\n", "'environment.rotate'"},
    };
    for (const Bad& b : bad) {
        const std::string e = inputErrorOf([&] { load(dir, b.text); });
        EXPECT_NE(e.find(b.fragment), std::string::npos) << b.text << "\n" << e;
    }
}

} // namespace
} // namespace texel
