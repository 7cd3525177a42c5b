// planMipLayout: mip-layout's checks before any device exists (the path the mip-layout fuzz
// target drives; cases it found are at the end). Nothing is ever written by it.
#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "tools/texel-render/mip_layout_plan.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

using namespace texel;
namespace fs = std::filesystem;

namespace {

struct Scratch {
    fs::path dir = fs::temp_directory_path() /
                   ("texel-mip-plan-" +
                    std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                    "-" + std::to_string(::getpid()));
    Scratch() {
        fs::remove_all(dir);
        fs::create_directories(dir);
        ImageData img = ImageData::make(5, 3, 4, PixelType::U8, ColorSpace::SRGB);
        saveImage(dir / "in.png", img);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

std::string errorOf(const MipLayoutCommand& cmd) {
    try {
        planMipLayout(cmd);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

} // namespace

TEST(MipLayoutPlan, OneLevelPathPerLevelOfTheFullChain) {
    Scratch s;
    MipLayoutCommand cmd;
    cmd.input = (s.dir / "in.png").string();
    cmd.output = (s.dir / "out.png").string();
    cmd.levelsDir = (s.dir / "levels").string();
    const MipLayoutPlan plan = planMipLayout(cmd);
    EXPECT_EQ(mipLevelCount(5, 3), 3u);
    ASSERT_EQ(plan.levelPaths.size(), 3u);
    EXPECT_EQ(plan.levelPaths[2], s.dir / "levels" / "level_02.png");
    EXPECT_EQ(plan.level0.channels, 4u);
    EXPECT_FALSE(fs::exists(s.dir / "levels")) << "the plan wrote something";
}

TEST(MipLayoutPlan, StyleAndFilterAreCheckedWithoutTheCommandLine) {
    Scratch s;
    MipLayoutCommand cmd;
    cmd.input = (s.dir / "in.png").string();
    cmd.output = (s.dir / "out.png").string();
    cmd.style = "spiral";
    EXPECT_EQ(errorOf(cmd), "--style spiral: use williams or pyramid");
    cmd.style = "pyramid";
    cmd.filter = "gauss";
    EXPECT_EQ(errorOf(cmd), "--filter gauss: use box or lanczos");
}

TEST(MipLayoutPlan, OutputThatIsAlsoALevelFileIsRefusedBeforeTheGpuRuns) {
    Scratch s;
    MipLayoutCommand cmd;
    cmd.input = (s.dir / "in.png").string();
    cmd.levelsDir = (s.dir / "levels").string();
    cmd.output = (s.dir / "levels" / "." / "level_01.png").string();
    EXPECT_NE(errorOf(cmd).find("is also a --levels file"), std::string::npos) << errorOf(cmd);
}

// Found by mip_layout_fuzzer (fuzz/regressions/mip_layout_fuzzer/input-name-too-long): an input
// name past NAME_MAX made the target's own std::filesystem::exists() throw; planMipLayout
// says why it cannot open the file, rather than "no such file".
TEST(MipLayoutPlan, InputNameTooLongIsAnInputErrorSayingSo) {
    Scratch s;
    MipLayoutCommand cmd;
    cmd.input = (s.dir / (std::string(300, 'f') + ".hdr")).string();
    cmd.output = (s.dir / "out.png").string();
    const std::string msg = errorOf(cmd);
    EXPECT_NE(msg.find(": cannot open: File name too long"), std::string::npos) << msg;
}

// Found by mip_layout_fuzzer (fuzz/regressions/mip_layout_fuzzer/levels-folder-trailing-slash):
// --levels with a trailing '/' puts each level in that folder; the target's own check had
// compared the folder's spelling.
TEST(MipLayoutPlan, LevelsFolderWithTrailingSlash) {
    Scratch s;
    MipLayoutCommand cmd;
    cmd.input = (s.dir / "in.png").string();
    cmd.output = (s.dir / "out.png").string();
    cmd.levelsDir = (s.dir / "levels").string() + "/";
    const MipLayoutPlan plan = planMipLayout(cmd);
    ASSERT_EQ(plan.levelPaths.size(), 3u);
    EXPECT_EQ(plan.levelPaths[0].lexically_normal(), s.dir / "levels" / "level_00.png");
    EXPECT_FALSE(fs::exists(s.dir / "levels")) << "the plan wrote something";
}
