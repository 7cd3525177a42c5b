// The output contract of texel-render and its mip-layout command: a run writes all its files
// (-o, --graphviz, --levels) or none of them; a failure leaves every output path as it was
// (absent, or byte-identical to before) and no temporary behind; only regular files are
// replaced. Runs the real binary, under a file-size limit where a write must fail part-way,
// with one rename of the commit failing (tests/cli/preload/fail_rename.cpp), or under an
// address-space limit where memory must run out.
#include "engine/core/image_data.h"
#include "engine/io/save_image.h"

#include "tests/cli/tool_run.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using texel::test::lineCount;
using texel::test::runTexelRender;
using texel::test::runTexelRenderFailingRenameTo;
using texel::test::runTexelRenderWithFileSizeLimit;
using texel::test::ToolRun;

class CliOutputs : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("texel_outputs_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        out = dir / "out.png";
    }
    void TearDown() override { fs::remove_all(dir); }

    static std::string contents(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
    fs::path writeFile(const std::string& name, const std::string& text) {
        std::ofstream(dir / name, std::ios::binary) << text;
        return dir / name;
    }
    // A 64x64 noise PNG: its layout (4x the pixels, incompressible) is far larger than it.
    fs::path noisePng() {
        auto img = texel::ImageData::make(64, 64, 4, texel::PixelType::U8, texel::ColorSpace::SRGB);
        std::mt19937 rng(5);
        for (std::byte& b : img.bytes)
            b = std::byte(rng());
        texel::saveImage(dir / "in.png", img);
        return dir / "in.png";
    }
    // Nothing in `dir` but `expected` (no temporary, no partial file).
    void expectOnly(std::initializer_list<std::string> expected) {
        for (const auto& e : fs::directory_iterator(dir)) {
            const std::string name = e.path().filename().string();
            EXPECT_NE(std::find(expected.begin(), expected.end(), name), expected.end())
                << "left behind: " << e.path();
        }
    }
    static void expectFailure(const ToolRun& r, int code, const std::string& mention) {
        std::printf("[ stderr   ] %s", r.stderrText.c_str());
        EXPECT_EQ(r.exitCode, code) << r.stderrText;
        EXPECT_EQ(lineCount(r.stderrText), 1u) << r.stderrText;
        EXPECT_NE(r.stderrText.find(mention), std::string::npos) << "should name " << mention;
    }

    fs::path dir, out;
};

// A bad --graphviz destination is found before anything is written: -o keeps its old file.
TEST_F(CliOutputs, BadGraphvizPathKeepsOutput) {
    writeFile("out.png", "previous");
    writeFile("plain", "a file, not a folder");
    expectFailure(runTexelRender("quad --width 32 --height 32 -o " + out.string() + " --graphviz " +
                                 (dir / "plain" / "g.dot").string()),
                  2, "is not a folder");
    EXPECT_EQ(contents(out), "previous");
    expectOnly({"out.png", "plain"});
}

// A FIFO, a directory or a device at an output path is an input error, never replaced.
TEST_F(CliOutputs, NonRegularOutputIsInputError) {
    ASSERT_EQ(::mkfifo(out.c_str(), 0600), 0);
    expectFailure(runTexelRender("quad --width 32 --height 32 -o " + out.string()), 2,
                  "not a regular file");
    EXPECT_TRUE(fs::is_fifo(out));
    fs::remove(out);

    fs::create_directory(out);
    expectFailure(runTexelRender("quad --width 32 --height 32 -o " + out.string()), 2,
                  "is a directory");
    EXPECT_TRUE(fs::is_directory(out));

    expectFailure(runTexelRender("quad --width 32 --height 32 -o " + (dir / "o.png").string() +
                                 " --graphviz /dev/null"),
                  2, "/dev/null");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    expectOnly({"out.png"});
}

// A name that fits NAME_MAX but leaves no room for its temporary's (12 bytes longer) is an input
// error before the render, as is a folder name past NAME_MAX; nothing is created.
TEST_F(CliOutputs, NameTooLongForItsTemporaryIsInputError) {
    const fs::path longName = dir / (std::string(240, 'n') + ".png"); // 244 + 12 > 255
    expectFailure(runTexelRender("quad --width 32 --height 32 -o " + longName.string()), 2,
                  "the file name is 244 bytes");
    const fs::path longFolder = dir / std::string(300, 'd') / "out.png";
    expectFailure(runTexelRender("quad --width 32 --height 32 -o " + longFolder.string()), 2,
                  "is 300 bytes");
    expectOnly({});
}

// A file-size limit (as a full disk) makes the PNG write fail part-way: exit 1 naming the file,
// the old file intact, --graphviz not written either, no temporary left.
TEST_F(CliOutputs, FileSizeLimitKeepsOldFiles) {
    writeFile("out.png", "previous");
    const fs::path dot = dir / "graph.dot";
    expectFailure(runTexelRenderWithFileSizeLimit(8, "default --width 400 --height 300 -o " +
                                                         out.string() + " --graphviz " +
                                                         dot.string()),
                  1, out.string());
    EXPECT_EQ(contents(out), "previous");
    EXPECT_FALSE(fs::exists(dot));
    expectOnly({"out.png"});
}

// mip-layout: a failing -o leaves no --levels files, before the work (a FIFO) and part-way
// through the writes (the layout past the file-size limit, after the levels were written).
TEST_F(CliOutputs, MipLayoutFailingOutputWritesNoLevels) {
    const fs::path in = noisePng();
    const fs::path levels = dir / "levels";
    ASSERT_EQ(::mkfifo(out.c_str(), 0600), 0);
    expectFailure(runTexelRender("mip-layout " + in.string() + " --levels " + levels.string() +
                                 " -o " + out.string()),
                  2, "not a regular file");
    EXPECT_FALSE(fs::exists(levels));
    fs::remove(out);

    writeFile("out.png", "previous");
    // level_00 (~17 KiB) fits in 24 KiB, the 128x128 layout does not.
    expectFailure(runTexelRenderWithFileSizeLimit(24, "mip-layout " + in.string() + " --levels " +
                                                          levels.string() + " -o " + out.string()),
                  1, out.string());
    EXPECT_EQ(contents(out), "previous");
    EXPECT_FALSE(fs::exists(levels)) << "the levels folder this run created is removed";
    expectOnly({"out.png", "in.png"});
}

ino_t inodeOf(const fs::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// The commit's second rename fails (-o was already replaced): -o is put back -- the very file it
// was, byte-identical -- --graphviz keeps its old file, and no temporary or backup is left.
// With -o absent before, it is absent after.
TEST_F(CliOutputs, RenameFailingPartWayPutsBackTheReplacedFiles) {
    const fs::path dot = dir / "graph.dot";
    writeFile("out.png", "previous");
    writeFile("graph.dot", "previous graph");
    const ino_t outInode = inodeOf(out);
    const std::string args =
        "quad --width 32 --height 32 -o " + out.string() + " --graphviz " + dot.string();
    expectFailure(runTexelRenderFailingRenameTo(dot.string(), args), 1,
                  dot.string() + ": cannot replace file: Input/output error; the files already "
                                 "replaced were put back");
    EXPECT_EQ(contents(out), "previous");
    EXPECT_EQ(inodeOf(out), outInode);
    EXPECT_EQ(contents(dot), "previous graph");
    expectOnly({"out.png", "graph.dot"});

    fs::remove(out);
    expectFailure(runTexelRenderFailingRenameTo(dot.string(), args), 1, dot.string());
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(contents(dot), "previous graph");
    expectOnly({"graph.dot"});
}

// mip-layout renames its --levels files, then -o: -o failing puts back the one level that
// existed, removes the others and the levels folder's new files, and leaves -o as it was.
TEST_F(CliOutputs, MipLayoutRenameFailingLastPutsBackEveryLevel) {
    const fs::path in = noisePng();
    const fs::path levels = dir / "levels";
    fs::create_directory(levels);
    std::ofstream(levels / "level_01.png") << "previous level 1";
    writeFile("out.png", "previous");
    expectFailure(runTexelRenderFailingRenameTo(out.string(), "mip-layout " + in.string() +
                                                                  " --levels " + levels.string() +
                                                                  " -o " + out.string()),
                  1, out.string() + ": cannot replace file");
    EXPECT_EQ(contents(out), "previous");
    EXPECT_EQ(contents(levels / "level_01.png"), "previous level 1");
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(levels))
        left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"level_01.png"});
    expectOnly({"out.png", "in.png", "levels"});
}

#if defined(__SANITIZE_ADDRESS__)
#define TEXEL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TEXEL_ASAN 1
#endif
#endif

// Out of memory outside the loaders: under a 2.5 GiB address-space limit (texel-render on
// lavapipe reserves ~1.4 GiB of it to start), a 16384x16384 frame cannot get its 1-2 GiB images.
// One line naming the stage, exit 1, and -o keeps its old file.
TEST_F(CliOutputs, OutOfMemoryNamesTheStageAndWritesNothing) {
#ifdef TEXEL_ASAN
    GTEST_SKIP() << "AddressSanitizer's shadow memory does not fit under ulimit -v";
#endif
    writeFile("out.png", "previous");
    const ToolRun r =
        texel::test::runShell(std::string("bash -c 'ulimit -v 2621440; exec ") + TEXEL_RENDER_EXE +
                              " quad --width 16384 --height 16384 -o " + out.string() + "'");
    expectFailure(r, 1, "texel-render: out of memory while ");
    EXPECT_EQ(contents(out), "previous");
    expectOnly({"out.png"});
}

// The good path writes every file, with the permissions of a newly created file (not mkstemp's
// 0600), and leaves no backup of the files it replaced.
TEST_F(CliOutputs, AllFilesWrittenOnSuccess) {
    const fs::path dot = dir / "graph.dot";
    writeFile("out.png", "previous");
    const ToolRun r = runTexelRender("quad --width 32 --height 32 -o " + out.string() +
                                     " --graphviz " + dot.string());
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(contents(dot).find("digraph"), std::string::npos);
    const mode_t mask = ::umask(0);
    ::umask(mask);
    struct stat st {};
    ASSERT_EQ(::stat(out.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
    expectOnly({"out.png", "graph.dot"});
}

} // namespace
