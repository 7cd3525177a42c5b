// texel-view's command line as a new user meets it (issue 22's "defects found"): --screenshot of
// an EXR is refused (the window's pixels are 8-bit), --list works as texel-render's, a missing
// display shows GLFW's own reason, the wait while pipelines are made is announced, and a size
// out of range names --width or --height.
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

namespace {

using namespace texel::test;

struct ToolOutput {
    int code;
    std::string out; // stdout and stderr
};

ToolOutput run(const std::string& command) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    std::string text;
    std::array<char, 512> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
        text.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

TEST(ViewerCommandLine, ExrScreenshotsAreRefusedAndListWorks) {
    const fs::path dir = testDir("cmdline");
    const ToolOutput exr =
        run(TEXEL_VIEW_EXE " quad --frames 1 --screenshot " + (dir / "x.exr").string());
    std::printf("[ message  ] %s", exr.out.c_str());
    EXPECT_EQ(exr.code, 2);
    EXPECT_NE(exr.out.find("a screenshot is a PNG"), std::string::npos) << exr.out;
    EXPECT_FALSE(fs::exists(dir / "x.exr"));
    const ToolOutput list = run(TEXEL_VIEW_EXE " --list");
    EXPECT_EQ(list.code, 0) << list.out;
    EXPECT_NE(list.out.find("built-in scenes"), std::string::npos);
    EXPECT_NE(list.out.find("forward"), std::string::npos);
    fs::remove_all(dir);
}

// texel-view shares texel-render's scene options (tools/common/scene_options.h): a size out of
// the scene's range names the option typed, not the output.width override it stands for, and
// is refused before any window or device exists.
TEST(ViewerCommandLine, SizeOptionsNameTheOptionTyped) {
    for (const char* option : {"--width", "--height"}) {
        const ToolOutput r = run(std::string(TEXEL_VIEW_EXE " quad --frames 1 ") + option +
                                 " 100000");
        std::printf("[ message  ] %s", r.out.c_str());
        EXPECT_EQ(r.code, 2);
        EXPECT_NE(r.out.find(std::string(option) + ": must be between 1 and 16384, got 100000"),
                  std::string::npos)
            << r.out;
        EXPECT_EQ(r.out.find("--set"), std::string::npos) << r.out;
    }
}

TEST(ViewerCommandLine, NoDisplayShowsGlfwsReason) {
    const ToolOutput r =
        run("env -u DISPLAY -u WAYLAND_DISPLAY " TEXEL_VIEW_EXE " quad --frames 1");
    std::printf("[ message  ] %s", r.out.c_str());
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("X11:"), std::string::npos) << "GLFW's own text is missing: " << r.out;
    EXPECT_NE(r.out.find("xvfb-run"), std::string::npos) << r.out;
}

TEST(ViewerCommandLine, ThePipelinesWaitIsAnnounced) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("preparing");
    ASSERT_EQ(runInWindow(dir, " quad --width 64 --height 48 --no-panel --frames 1"), 0)
        << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");
    EXPECT_NE(out.find("texel-view: preparing quad (uploads and pipelines) ..."), std::string::npos)
        << out;
    fs::remove_all(dir);
}

} // namespace
