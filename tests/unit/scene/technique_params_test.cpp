// Technique parameters: the scene keeps a material's unknown keys raw (with where they came
// from) and TechniqueParams::check holds them to a technique's declaration.
#include "engine/scene/scene_loader.h"
#include "engine/scene/technique_params.h"
#include "tests/unit/scene/scene_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace texel {
namespace {

std::vector<ParamDecl> decls() {
    ParamDecl scale{"bump_scale", ParamType::Float, 1.0, 0.0, 10.0, {}, "height scale"};
    ParamDecl shells{"shells", ParamType::Int, 16.0, 1.0, 64.0, {}, "shell count"};
    ParamDecl mode{"mode", ParamType::Choice, std::string("a"), 0, 0, {"a", "b"}, "a mode"};
    ParamDecl on{"shadowed", ParamType::Bool, true, 0, 0, {}, "casts shadows"};
    return {scale, shells, mode, on};
}

Scene withMaterial(const std::string& material) {
    return loadSceneText("[[mesh]]\nshape = \"plane\"\n[mesh.material]\n" + material, "t.toml",
                         ".");
}

TEST(TechniqueParams, LoaderKeepsUnknownMaterialKeysForTheTechnique) {
    Scene s = withMaterial("technique = \"bumpy\"\nbump_scale = 2.5\nmode = \"b\"\n");
    EXPECT_EQ(s.meshes[0].material.technique, "bumpy");
    TechniqueParams p = s.meshes[0].material.params;
    p.check(decls(), "bumpy", "mesh.0.material");
    EXPECT_EQ(p.number("bump_scale"), 2.5);
    EXPECT_EQ(p.choice("mode"), "b");
    EXPECT_EQ(p.integer("shells"), 16); // defaults filled in
    EXPECT_TRUE(p.flag("shadowed"));
}

TEST(TechniqueParams, UndeclaredKeyNamesMeshKeyTechniqueAndLine) {
    Scene s = withMaterial("texture = \"checker\"\nbump_scal = 2.5\n");
    const std::string msg = test::inputErrorOf(
        [&] { s.meshes[0].material.params.check(decls(), "bumpy", "mesh.0.material"); });
    EXPECT_EQ(msg, "t.toml:5: 'mesh.0.material.bump_scal' is not a parameter of technique 'bumpy' "
                   "(it takes bump_scale, shells, mode, shadowed; or a misspelt material key)");
}

TEST(TechniqueParams, ValuesAreHeldToTheirDeclaration) {
    auto error = [](const std::string& line) {
        Scene s = withMaterial(line + "\n");
        return test::inputErrorOf(
            [&] { s.meshes[0].material.params.check(decls(), "bumpy", "mesh.0.material"); });
    };
    EXPECT_NE(error("bump_scale = 11").find("must be between 0 and 10, got number 11"),
              std::string::npos);
    EXPECT_NE(error("bump_scale = \"big\"").find("must be a number"), std::string::npos);
    EXPECT_NE(error("shells = 2.5").find("must be an integer"), std::string::npos);
    EXPECT_NE(error("mode = \"c\"").find("must be one of a, b, got string 'c'"),
              std::string::npos);
    EXPECT_NE(error("shadowed = 1").find("must be a boolean"), std::string::npos);
    EXPECT_NE(error("bump_scale = nan").find("must be finite"), std::string::npos);
    // Beyond 2^53: no exact double, which toml++ reports as an empty optional.
    EXPECT_NE(error("shells = 9223372036854775807").find("must be between 1 and 64"),
              std::string::npos);
}

// Arrays are NumberList parameters (sines' frequencies, amplitudes, phases): held to their
// width, length and range; a table is still no parameter value.
TEST(TechniqueParams, ArraysAreHeldToTheirListDeclaration) {
    const std::vector<ParamDecl> lists = {
        numberListParam("weights", 1, 3, 0, 1, {{0.5}}, "weights"),
        numberListParam("dirs", 3, 2, -1, 1, {{1, 0, 0}}, "directions")};
    auto error = [&](const std::string& line) {
        return test::inputErrorOf([&] {
            Scene s = withMaterial(line + "\n");
            s.meshes[0].material.params.check(lists, "listy", "mesh.0.material");
        });
    };
    Scene s = withMaterial("weights = [0.25, 1]\ndirs = [[0, 1, 0], [0, 0, -1]]\n");
    s.meshes[0].material.params.check(lists, "listy", "mesh.0.material");
    EXPECT_EQ(s.meshes[0].material.params.numbers("weights").values,
              (std::vector<double>{0.25, 1.0}));
    EXPECT_EQ(s.meshes[0].material.params.numbers("dirs").items(), 2u);
    EXPECT_NE(error("weights = [0.1, 0.2, 0.3, 0.4]").find("must be an array of 1 to 3 numbers"),
              std::string::npos);
    EXPECT_NE(error("weights = [[0.1, 0.2, 0.3]]").find("must be an array of 1 to 3 numbers"),
              std::string::npos);
    EXPECT_NE(error("weights = [2]").find("must hold numbers between 0 and 1"),
              std::string::npos);
    EXPECT_NE(error("dirs = [1, 0, 0]").find("must be an array of 1 to 2 arrays of 3 numbers"),
              std::string::npos);
    EXPECT_NE(error("dirs = [[1, 0], [0, 1, 0]]").find("must hold arrays of one length"),
              std::string::npos);
    EXPECT_NE(error("weights = 0.5").find("must be an array"), std::string::npos);
    EXPECT_NE(test::inputErrorOf([] { withMaterial("offsets = {a = 1}\n"); })
                  .find("'mesh.0.material.offsets' must be a boolean, number, string or array"),
              std::string::npos);
}

TEST(TechniqueParams, OverridesCarryTheirOption) {
    Scene s = loadScene("quad", {"material.bump_scale=20"});
    const std::string msg = test::inputErrorOf(
        [&] { s.meshes[0].material.params.check(decls(), "bumpy", "mesh.0.material"); });
    EXPECT_EQ(msg.rfind("--set material.bump_scale=20: 'mesh.0.material.bump_scale'", 0), 0u)
        << msg;
}

// An Image parameter is a built-in choice or a path to an existing image file, resolved against
// the scene's folder; only paths are listed for the upload.
TEST(TechniqueParams, ImagesAreChoicesOrExistingImageFiles) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "texel_params";
    std::filesystem::create_directories(dir / "maps");
    { std::ofstream(dir / "maps" / "h.png") << "not decoded here"; }
    ParamDecl height{"height", ParamType::Image, std::string("sine"), 0, 0, {"sine"}, "h"};
    auto check = [&](const std::string& value) {
        Scene s = loadSceneText("[[mesh]]\nshape = \"plane\"\n[mesh.material]\nheight = \"" +
                                    value + "\"\n",
                                "t.toml", dir);
        s.meshes[0].material.params.check({height}, "bumpy", "mesh.0.material", dir);
        return s.meshes[0].material.params;
    };
    const TechniqueParams builtin = check("sine");
    EXPECT_FALSE(builtin.isImage("height"));
    EXPECT_TRUE(builtin.images().empty());
    const TechniqueParams file = check("maps/h.png");
    EXPECT_TRUE(file.isImage("height"));
    ASSERT_EQ(file.images().size(), 1u);
    EXPECT_EQ(file.images()[0].path, dir / "maps" / "h.png");
    EXPECT_EQ(file.choice("height"), (dir / "maps" / "h.png").string());
    auto error = [&](const std::string& value) {
        return test::inputErrorOf([&] { check(value); });
    };
    EXPECT_NE(error("maps/none.png").find("'mesh.0.material.height' must be one of sine or an "
                                          "image file: '" +
                                          (dir / "maps" / "none.png").string() +
                                          "': no such file"),
              std::string::npos)
        << error("maps/none.png");
    EXPECT_NE(error("maps").find("not a regular file"), std::string::npos);
    { std::ofstream(dir / "maps" / "h.txt") << "x"; }
    EXPECT_NE(error("maps/h.txt").find("not an image file"), std::string::npos);
    EXPECT_NE(error("").find("must be one of sine or an image file, got ''"), std::string::npos);
    EXPECT_EQ(describeParam(height), "one of sine or an image file; default 'sine'");
}

TEST(TechniqueParams, DescribedForDocs) {
    EXPECT_EQ(describeParam(decls()[0]), "number in [0, 10], default 1");
    EXPECT_EQ(describeParam(decls()[2]), "one of a, b; default 'a'");
}

} // namespace
} // namespace texel
