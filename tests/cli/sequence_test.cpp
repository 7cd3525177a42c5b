// texel-render's sequences (tools/texel-render/sequence.h), run as a user would: --turntable N
// and --sweep KEY=A:B:N write numbered frames whose pictures are texel-render's with the frame's
// --set; --frames I:J renders a sub-range whose files are byte-identical to the whole run's; a
// bad spec is one error line, exit 2, and no file; progress is printed only to a terminal.
#include "engine/io/load_image.h"
#include "tests/cli/tool_run.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;
using texel::test::lineCount;
using texel::test::runShell;
using texel::test::runTexelRender;
using texel::test::ToolRun;

class CliSequences : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("texel_sequence_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        // A cube on a plane, seen from (0, 1, 4): a turn of the camera shows.
        scene = dir / "scene.toml";
        std::ofstream(scene)
            << "name = \"seq\"\n[camera]\nposition = [0.0, 1.0, 4.0]\n"
               "target = [0.0, 0.0, 0.0]\n[[light]]\ndirection = [-1.0, -1.0, -0.5]\n"
               "[[mesh]]\nshape = \"cube\"\nrotate = [0.0, 20.0, 0.0]\n"
               "[mesh.material]\ncolor = [0.9, 0.5, 0.2]\n"
               "[[mesh]]\nshape = \"plane\"\nscale = [3.0, 3.0, 3.0]\n"
               "translate = [0.0, -1.0, 0.0]\n";
    }
    void TearDown() override { fs::remove_all(dir); }
    static std::string bytes(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
    std::string render(const std::string& args) {
        return scene.string() + " --width 64 --height 48 " + args;
    }
    static bool samePixels(const fs::path& a, const fs::path& b) {
        const texel::ImageData x = texel::loadImage(a), y = texel::loadImage(b);
        return x.width == y.width && x.height == y.height && x.bytes == y.bytes;
    }
    fs::path dir, scene;
};

std::string exact(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

TEST_F(CliSequences, ATurntableTurnsTheCameraAndARangeReRendersTheSameFiles) {
    const ToolRun all = runTexelRender(render("--turntable 4 -o " + (dir / "t.png").string()));
    ASSERT_EQ(all.exitCode, 0) << all.stderrText;
    EXPECT_EQ(all.stderrText, "") << "progress only on a terminal";
    for (int k = 0; k < 4; ++k)
        EXPECT_TRUE(fs::exists(dir / ("t_000" + std::to_string(k) + ".png"))) << k;
    EXPECT_FALSE(fs::exists(dir / "t.png"));
    EXPECT_FALSE(fs::exists(dir / "t_0004.png"));

    // Frame 1 of 4: the camera turned by 90 degrees about its up axis (+y) around the target,
    // counter-clockwise seen from above: (0, 1, 4) -> (4, 1, 0).
    const glm::dvec3 p = glm::dvec3(glm::rotate(glm::dmat4(1.0), M_PI / 2, glm::dvec3(0, 1, 0)) *
                                    glm::dvec4(0.0, 1.0, 4.0, 0.0));
    EXPECT_NEAR(p.x, 4.0, 1e-12);
    EXPECT_NEAR(p.z, 0.0, 1e-12);
    const std::string set =
        "camera.position=[" + exact(p.x) + "," + exact(p.y) + "," + exact(p.z) + "]";
    ASSERT_EQ(runTexelRender(render("--set " + set + " -o " + (dir / "one.png").string())).exitCode,
              0);
    EXPECT_TRUE(samePixels(dir / "t_0001.png", dir / "one.png")) << "frame 1 is not --set " << set;
    EXPECT_FALSE(samePixels(dir / "t_0000.png", dir / "t_0001.png"));

    // Frames 2 to 3 alone, in another run: the same files, byte for byte; nothing else written.
    const ToolRun part =
        runTexelRender(render("--turntable 4 --frames 2:3 -o " + (dir / "r.png").string()));
    ASSERT_EQ(part.exitCode, 0) << part.stderrText;
    EXPECT_FALSE(fs::exists(dir / "r_0000.png"));
    EXPECT_FALSE(fs::exists(dir / "r_0001.png"));
    for (const char* k : {"2", "3"})
        EXPECT_EQ(bytes(dir / (std::string("r_000") + k + ".png")),
                  bytes(dir / (std::string("t_000") + k + ".png")))
            << "frame " << k;
}

TEST_F(CliSequences, ASweepFrameIsTheSetOfItsValue) {
    const ToolRun run =
        runTexelRender(render("--sweep material.ambient=0:0.5:3 -o " + (dir / "s.png").string()));
    ASSERT_EQ(run.exitCode, 0) << run.stderrText;
    // Frame k of N has A + (B - A) k / (N - 1): 0, 0.25, 0.5.
    ASSERT_EQ(runTexelRender(render("--set material.ambient=0.25 -o " + (dir / "q.png").string()))
                  .exitCode,
              0);
    EXPECT_TRUE(samePixels(dir / "s_0001.png", dir / "q.png"));
    EXPECT_FALSE(samePixels(dir / "s_0000.png", dir / "s_0002.png"));
    // A single frame of it, re-rendered: the same bytes.
    ASSERT_EQ(runTexelRender(render("--sweep material.ambient=0:0.5:3 --frames 2:2 -o " +
                                    (dir / "x.png").string()))
                  .exitCode,
              0);
    EXPECT_EQ(bytes(dir / "x_0002.png"), bytes(dir / "s_0002.png"));
}

TEST_F(CliSequences, BadSpecsAreOneLineAndExit2WithNoFile) {
    const std::string out = " -o " + (dir / "bad.png").string();
    for (const std::string& args :
         {std::string("--sweep foo"), std::string("--sweep =0:1:2"),
          std::string("--sweep material.ambient=0:1"),
          std::string("--sweep material.ambient=0:x:3"),
          std::string("--sweep material.ambient=0:1:0"),
          std::string("--sweep material.ambient=0:1:2:3"),
          std::string("--sweep material.ambient=0:5:3"),
          std::string("--sweep material.nokey=0:1:3"), std::string("--turntable 0"),
          std::string("--turntable x"), std::string("--turntable 4 --sweep material.ambient=0:1:2"),
          std::string("--frames 1:2"), std::string("--turntable 4 --frames 3:1"),
          std::string("--turntable 4 --frames 0:4"), std::string("--turntable 4 --frames 2"),
          std::string("--turntable 4 --frames a:b")}) {
        const ToolRun r = runTexelRender(render(args + out));
        std::printf("[ message  ] %-44s -> %s", args.c_str(), r.stderrText.c_str());
        EXPECT_EQ(r.exitCode, 2) << args;
        EXPECT_EQ(lineCount(r.stderrText), 1u) << args << ": " << r.stderrText;
        for (const auto& entry : fs::directory_iterator(dir))
            EXPECT_EQ(entry.path().extension(), ".toml") << args << " wrote " << entry.path();
    }
}

// On a terminal (script(1) gives the run a pseudo-terminal) the run says how far it is.
TEST_F(CliSequences, ProgressIsShownOnATerminal) {
    if (runShell("command -v script").exitCode != 0) GTEST_SKIP() << "no script(1) (bsdutils)";
    const fs::path log = dir / "terminal.txt";
    const ToolRun r =
        runShell("script -qec '" + std::string(TEXEL_RENDER_EXE) + " " +
                 render("--turntable 2 -o " + (dir / "p.png").string()) + "' " + log.string());
    ASSERT_EQ(r.exitCode, 0);
    const std::string text = bytes(log);
    std::printf("[ measured ] terminal: %s\n", text.c_str());
    EXPECT_NE(text.find("frame 1 done (2 of 2)"), std::string::npos) << text;
}

} // namespace
