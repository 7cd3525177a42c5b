// An output never replaces an input (README, "What happens to output files"): every output
// destination of texel-render and mip-layout is compared by identity with every file the run
// reads, before any work. Each case: exit 2, one stderr line naming both files, the input
// byte-identical afterwards and no temporary left beside it. Runs the real binary.
#include "engine/io/save_image.h"

#include "tests/cli/tool_run.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using texel::test::lineCount;
using texel::test::runTexelRender;
using texel::test::ToolRun;

std::string contents(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

class OutputIsNotInput : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("texel_io_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir / "sub");
    }
    void TearDown() override { fs::remove_all(dir); }

    fs::path write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name, std::ios::binary) << text;
        return dir / name;
    }
    // A small 8-bit RGBA PNG, a gradient so that no render could reproduce its bytes.
    fs::path png(const std::string& name, uint32_t size = 16) {
        texel::ImageData img =
            texel::ImageData::make(size, size, 4, texel::PixelType::U8, texel::ColorSpace::SRGB);
        for (size_t i = 0; i < img.bytes.size(); ++i)
            img.bytes[i] = std::byte(i * 7 % 251);
        texel::saveImage(dir / name, img);
        return dir / name;
    }

    // Runs `args`; expects exit 2 and one line naming `output` and `input`, with `kept` (the
    // input file) byte-identical and nothing else new in its folder.
    void expectRefused(const std::string& args, const std::string& output, const std::string& input,
                       const fs::path& kept) {
        const std::string before = contents(kept);
        size_t filesBefore = 0;
        for (auto it = fs::directory_iterator(kept.parent_path()); it != fs::directory_iterator();
             ++it)
            ++filesBefore;
        const ToolRun r = runTexelRender(args);
        std::printf("[ stderr   ] %s", r.stderrText.c_str());
        EXPECT_EQ(r.exitCode, 2) << r.stderrText;
        EXPECT_EQ(lineCount(r.stderrText), 1u) << r.stderrText;
        EXPECT_NE(r.stderrText.find(output), std::string::npos) << "should name " << output;
        EXPECT_NE(r.stderrText.find(input), std::string::npos) << "should name " << input;
        EXPECT_NE(r.stderrText.find("which this run reads"), std::string::npos);
        EXPECT_EQ(contents(kept), before) << kept << " was changed";
        size_t filesAfter = 0;
        for (auto it = fs::directory_iterator(kept.parent_path()); it != fs::directory_iterator();
             ++it)
            ++filesAfter;
        EXPECT_EQ(filesAfter, filesBefore) << "a file was left in " << kept.parent_path();
    }

    fs::path dir;
};

// -o as the material's texture, spelt four ways: the same path, through "sub/..", a hard link
// and a symbolic link to it.
TEST_F(OutputIsNotInput, OutputIsTheTexture) {
    const fs::path wall = png("wall.png");
    const std::string args = "quad --width 32 --height 32 --set material.texture=" + wall.string();
    expectRefused(args + " -o " + wall.string(), "-o " + wall.string(), "mesh.0.material.texture",
                  wall);
    const std::string dotted = (dir / "sub" / ".." / "wall.png").string();
    expectRefused(args + " -o " + dotted, "-o " + dotted, wall.string(), wall);
    fs::create_hard_link(wall, dir / "hard.png");
    expectRefused(args + " -o " + (dir / "hard.png").string(), "hard.png", wall.string(), wall);
    fs::create_symlink(wall, dir / "link.png");
    expectRefused(args + " -o " + (dir / "link.png").string(), "link.png", wall.string(), wall);
    // And the texture named through a link while -o names the file itself.
    expectRefused("quad --width 32 --height 32 --set material.texture=" +
                      (dir / "link.png").string() + " -o " + wall.string(),
                  "-o " + wall.string(), "link.png", wall);
}

TEST_F(OutputIsNotInput, OutputIsTheBumpHeightImage) {
    const fs::path height = png("height.png");
    expectRefused("bump --width 32 --height 32 --set mesh.0.material.height=" + height.string() +
                      " -o " + height.string(),
                  "-o " + height.string(), "mesh.0.material.height", height);
}

TEST_F(OutputIsNotInput, GraphvizIsTheDecalPattern) {
    const fs::path pattern = png("pattern.png");
    expectRefused(
        "detail-methods --width 32 --height 32 --set decal.0.pattern=" + pattern.string() + " -o " +
            (dir / "out.png").string() + " --graphviz " + pattern.string(),
        "--graphviz " + pattern.string(), "decal.0.pattern", pattern);
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST_F(OutputIsNotInput, GraphvizIsTheObjOrTheSceneFile) {
    const fs::path obj = write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                          "f 1/1 2/2 3/3\n");
    const fs::path scene =
        write("scene.toml", "[[mesh]]\nfile = \"tri.obj\"\n[output]\nwidth = 32\nheight = 32\n");
    const std::string out = " -o " + (dir / "out.png").string();
    expectRefused(scene.string() + out + " --graphviz " + obj.string(), "--graphviz", "mesh.0.file",
                  obj);
    expectRefused(scene.string() + out + " --graphviz " + scene.string(), "--graphviz",
                  "the scene file", scene);
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

// A TOML scene file named scene.png, rendered to itself.
TEST_F(OutputIsNotInput, OutputIsTheSceneFile) {
    const fs::path scene =
        write("scene.png", "[[mesh]]\nshape = \"plane\"\n[output]\nwidth = 32\nheight = 32\n");
    expectRefused(scene.string() + " -o " + scene.string(), "-o " + scene.string(),
                  "the scene file", scene);
}

TEST_F(OutputIsNotInput, MipLayoutOutputIsItsInput) {
    const fs::path input = png("in.png");
    expectRefused("mip-layout " + input.string() + " -o " + input.string(), "-o " + input.string(),
                  "the input image", input);
    fs::create_symlink(input, dir / "sub" / "link.png");
    expectRefused("mip-layout " + input.string() + " -o " + (dir / "sub" / "link.png").string(),
                  "link.png", "the input image", input);
}

// An input named like a level file, with --levels its own folder: level_00.png would be it.
TEST_F(OutputIsNotInput, MipLayoutLevelIsItsInput) {
    const fs::path input = png("level_00.png");
    expectRefused("mip-layout " + input.string() + " -o " + (dir / "sub" / "out.png").string() +
                      " --levels " + dir.string(),
                  "--levels " + input.string(), "the input image", input);
    EXPECT_FALSE(fs::exists(dir / "sub" / "out.png"));
    EXPECT_FALSE(fs::exists(dir / "level_01.png"));
}

// The check compares files, not names: an output beside the inputs, a new file, is written.
TEST_F(OutputIsNotInput, AnOutputBesideTheInputsIsWritten) {
    const fs::path wall = png("wall.png");
    const ToolRun r =
        runTexelRender("quad --width 32 --height 32 --set material.texture=" + wall.string() +
                       " -o " + (dir / "wall2.png").string());
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_TRUE(fs::exists(dir / "wall2.png"));
}

} // namespace

namespace {

// The CLI tests that expect a quiet stderr read texel's own lines: a sanitizer runtime's
// "==PID==" lines (a missing llvm-symbolizer on a bare Debian) are not texel's messages.
TEST(ToolRun, TexelMessagesLeaveOutTheSanitizersLines) {
    EXPECT_EQ(texel::test::texelMessages("==4242==WARNING: invalid path to external symbolizer!\n"),
              "");
    EXPECT_EQ(texel::test::texelMessages("==1==WARNING: x\ntexel-render: a.png: no such file\n"),
              "texel-render: a.png: no such file\n");
    EXPECT_EQ(texel::test::texelMessages("validation error: VUID-x\n"),
              "validation error: VUID-x\n");
    EXPECT_EQ(texel::test::texelMessages("== not a pid ==\n"), "== not a pid ==\n");
}

} // namespace
