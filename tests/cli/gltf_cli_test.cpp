// texel-render with a glTF model in place of a scene: a good model renders (exit 0, the image
// written, --set honoured); every broken file of Debian's assimp-testmodels glTF corpus is exit
// 2, one line naming the file and the culprit, and nothing written. Skips without the package.
#include "tests/cli/tool_run.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

using texel::test::lineCount;
using texel::test::runTexelRender;

const fs::path kModels = "/usr/share/assimp/models/glTF2";

class GltfCli : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!fs::is_directory(kModels))
            GTEST_SKIP() << kModels.string()
                         << " is absent: install Debian's assimp-testmodels (tools/texel.sh does)";
        dir = fs::temp_directory_path() /
              ("texel_gltf_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        out = dir / "out.png";
    }
    void TearDown() override { fs::remove_all(dir); }

    void expectRefused(const std::string& model, const std::string& culprit) {
        SCOPED_TRACE(model);
        const fs::path path = kModels / model;
        const texel::test::ToolRun r = runTexelRender(
            path.string() + " --set output.width=64 --set output.height=64 -o " + out.string());
        std::printf("[ stderr   ] %s", r.stderrText.c_str());
        EXPECT_EQ(r.exitCode, 2) << r.stderrText;
        EXPECT_EQ(lineCount(r.stderrText), 1u) << r.stderrText;
        EXPECT_NE(r.stderrText.find(path.string()), std::string::npos) << "should name the file";
        EXPECT_NE(r.stderrText.find(culprit), std::string::npos) << "should say: " << culprit;
        EXPECT_FALSE(fs::exists(out)) << "an output file was written";
        EXPECT_TRUE(fs::is_empty(dir)) << "something was left in " << dir;
    }

    fs::path dir, out;
};

TEST_F(GltfCli, ModelFileRendersWithSetOverrides) {
    const texel::test::ToolRun r = runTexelRender(
        (kModels / "BoxTextured-glTF-Binary/BoxTextured.glb").string() +
        " --set output.width=64 --set output.height=64 --set material.technique=normal -o " +
        out.string());
    std::printf("[ stderr   ] %s", r.stderrText.c_str());
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_TRUE(fs::exists(out));
}

// A model that loads (with notes) but that the technique refuses: still exactly one line.
TEST_F(GltfCli, TechniqueRefusingTheModelIsOneLine) {
    const texel::test::ToolRun r = runTexelRender(
        (kModels / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb").string() +
        " --set output.width=64 --set output.height=64 --set material.technique=normal -o " +
        out.string());
    std::printf("[ stderr   ] %s", r.stderrText.c_str());
    EXPECT_EQ(r.exitCode, 2) << r.stderrText;
    EXPECT_EQ(lineCount(r.stderrText), 1u) << r.stderrText;
    EXPECT_NE(r.stderrText.find("needs the mesh's uv"), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(GltfCli, IndexOutOfRange) {
    expectRefused("IndexOutOfRange/IndexOutOfRange.gltf", "index");
    expectRefused("IndexOutOfRange/AllIndicesOutOfRange.gltf", "index");
}

TEST_F(GltfCli, WrongTypes) {
    for (const char* f :
         {"badArray", "badExtension", "badNumber", "badObject", "badString", "badUint"})
        expectRefused(std::string("wrongTypes/") + f + ".gltf", ": ");
}

TEST_F(GltfCli, SchemaFailure) {
    expectRefused("SchemaFailures/sceneWrongType.gltf", "scene");
}

TEST_F(GltfCli, MissingBin) {
    expectRefused("MissingBin/BoxTextured.gltf", "BoxTextured0.bin");
}

TEST_F(GltfCli, Infinites) {
    expectRefused("BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "infinite");
}

// Its truncated meshes read from a buffer view that reaches past the buffer.
TEST_F(GltfCli, IncorrectVertexArrays) {
    expectRefused("IncorrectVertexArrays/Cube.gltf", "reaches past buffer 0");
}

TEST_F(GltfCli, NoRootNode) {
    expectRefused("TestNoRootNode/NoScene.gltf", "no scene");
    expectRefused("TestNoRootNode/SceneWithoutNodes.gltf", "draws nothing");
}

TEST_F(GltfCli, PointsAndLinesAreRefused) {
    const std::string dir = "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_";
    expectRefused(dir + "00.gltf", "draws points");
    expectRefused(dir + "01.gltf", "draws lines");
    expectRefused(dir + "09.gltf", "draws a line loop");
    expectRefused(dir + "10.gltf", "draws a line strip");
}

TEST_F(GltfCli, RecursiveNodesAreACycleNotAHang) {
    expectRefused("RecursiveNodes/RecursiveNodes.gltf", "cycle");
}

} // namespace
