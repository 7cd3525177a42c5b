// A real minimize and restore: the test's own Xvfb runs a window manager (twm, Debian's; Xvfb
// alone has none, so an iconify request would go unanswered), the viewer's script iconifies its
// window (glfwIconifyWindow: an ICCCM WM_CHANGE_STATE the window manager answers by unmapping
// the window and setting WM_STATE to Iconic), and the test restores it from outside as a user
// would (xdotool windowmap: a map request the window manager answers by de-iconifying). While
// minimized the viewer renders nothing and sleeps (no frame, almost no CPU time); restored, it
// makes the swapchain again with no validation message and the next screenshot has the window's
// size and texel-render's picture.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace {

using namespace texel::test;

// The user and system CPU time `pid` has used so far, in seconds (/proc/PID/stat, fields 14 and
// 15, in clock ticks), or -1.
double cpuSeconds(pid_t pid) {
    std::istringstream in(readText("/proc/" + std::to_string(pid) + "/stat"));
    std::string field;
    // Field 2 (the command) is in parentheses and may hold blanks: skip past its ')'.
    std::getline(in, field, ')');
    long long utime = -1, stime = -1;
    for (int i = 3; i <= 15 && in >> field; ++i) {
        if (i == 14) utime = std::stoll(field);
        if (i == 15) stime = std::stoll(field);
    }
    if (utime < 0 || stime < 0) return -1;
    return double(utime + stime) / double(::sysconf(_SC_CLK_TCK));
}

// Waits up to a minute for `text` in `file`.
bool waitForText(const fs::path& file, const std::string& text) {
    for (int i = 0; i < 240 && readText(file).find(text) == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    return readText(file).find(text) != std::string::npos;
}

// N of the line "texel-view: frame N<what>..." in `text`, or empty.
std::string frameOfLine(const std::string& text, const std::string& what) {
    const size_t at = text.find(what);
    if (at == std::string::npos) return {};
    const size_t line = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
    return after(text.substr(line, at - line + 1), "texel-view: frame ", ":");
}

// Waits up to 20 s for twm to manage the screen of `x`. twm selects SubstructureRedirect on the
// root window, then makes its own windows there (its info and size windows): from a child of
// the root on (the viewer is not started yet, so any is twm's), the viewer's map request and
// its iconify message (WM_CHANGE_STATE, sent to the root) queue for twm. A viewer started
// before would map its window unmanaged and iconify into nothing ("the window manager did not
// iconify the window").
bool waitForWindowManager(const XvfbServer& x) {
    const std::string managed =
        x.env() + " xwininfo -root -children | grep -Eq '[1-9][0-9]* child'";
    for (int i = 0; i < 200; ++i) {
        if (runCommand(managed) == 0) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

// Ends a process this test started when the test ends, however it ends.
struct StopAtEnd {
    pid_t pid;
    ~StopAtEnd() { stop(pid); }
};

TEST(ViewerMinimize, AMinimizedWindowWaitsAndItsRestoreRemakesTheSwapchain) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0 ||
        runCommand("command -v twm") != 0 || runCommand("command -v xwininfo") != 0)
        GTEST_SKIP() << "Xvfb, xwd, xdotool, twm or xwininfo not installed (Debian xvfb, x11-apps, "
                        "xdotool, twm, x11-utils)";
    const fs::path dir = testDir("minimize");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    // No title bars, no interactive placement (twm's default asks for a click), an iconified
    // window only unmapped (no icon window: restoring is a map request), and X's built-in font
    // (twm exits when its default fonts are missing, as they are in a bare Xvfb).
    const fs::path twmrc = dir / "twmrc";
    std::ofstream(twmrc) << "NoTitle\nRandomPlacement\nIconifyByUnmapping\n";
    for (const char* font : {"TitleFont", "ResizeFont", "MenuFont", "IconFont", "IconManagerFont"})
        std::ofstream(twmrc, std::ios::app) << font << " \"fixed\"\n";
    const StopAtEnd twm{spawn({"twm", "-f", twmrc.string()}, x.env(), {})};
    ASSERT_GT(twm.pid, 0);
    ASSERT_TRUE(waitForWindowManager(x)) << "twm did not start managing the screen";

    const fs::path ready = dir / "ready.png", shot = dir / "restored.png", out = dir / "out.txt",
                   script = dir / "minimize.txt";
    std::ofstream(script) << "1 screenshot " << ready.string() << "\n2 minimize\n4 screenshot "
                          << shot.string() << "\n";
    const pid_t view = spawn({TEXEL_VIEW_EXE, "quad", "--width", "160", "--height", "120",
                              "--no-panel", "--validate", "--frames", "6", "--script",
                              script.string()},
                             x.env(), {}, out);
    StopAtEnd viewer{view};
    ASSERT_TRUE(waitForFile(ready)) << "texel-view did not start:\n" << readText(out);
    ASSERT_TRUE(waitForText(out, "minimized, waiting"))
        << "the window manager did not iconify the window:\n" << readText(out);

    // Minimized: the window is not viewable, and over 1.5 s the viewer renders no frame and
    // uses almost no CPU (rendering quad at 160x120 takes a whole core here).
    const int visible =
        runCommand(x.env() + " xdotool search --onlyvisible --name texel-view");
    const double cpu0 = cpuSeconds(view);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    const double cpu1 = cpuSeconds(view);
    const std::string whileMinimized = readText(out);
    std::printf("[ measured ] minimized for 1.5 s: %.3f s of CPU time; window %s\n", cpu1 - cpu0,
                visible == 0 ? "still viewable" : "not viewable");
    EXPECT_NE(visible, 0) << "the iconified window is still viewable";
    EXPECT_GE(cpu0, 0.0);
    EXPECT_LT(cpu1 - cpu0, 0.15);
    EXPECT_EQ(whileMinimized.find("restored"), std::string::npos) << whileMinimized;
    EXPECT_FALSE(fs::exists(shot)) << "a frame was rendered while minimized";

    // Restored from outside: the viewer goes on from the frame it stopped at and ends by itself.
    // The map request is sent without xdotool's --sync: restored, the viewer renders its last
    // frames and closes its window at once, so a --sync wait for the map could find the window
    // gone and fail though the restore worked (CI saw exactly that). The viewer's own
    // "restored" line is the evidence that the map arrived.
    const int mapped = runCommand(x.env() + " xdotool search --name texel-view windowmap");
    const bool restored = waitForText(out, ": restored");
    const int code = exitCode(view);
    viewer.pid = -1;
    EXPECT_EQ(mapped, 0) << "xdotool could not send the map request";
    EXPECT_TRUE(restored) << "the viewer did not report its restore:\n" << readText(out);
    const std::string text = readText(out);
    ASSERT_EQ(code, 0) << "texel-view failed or the validation layer reported something:\n"
                       << text;
    const std::string minimizedAt = frameOfLine(text, ": minimized, waiting"),
                      restoredAt = frameOfLine(text, ": restored");
    std::printf("[ measured ] minimized at frame %s, restored at frame %s: %s\n",
                minimizedAt.c_str(), restoredAt.c_str(),
                after(text, ": restored ", "\n").c_str());
    EXPECT_FALSE(minimizedAt.empty()) << text;
    EXPECT_EQ(restoredAt, minimizedAt) << "frames were rendered while minimized:\n" << text;
    EXPECT_NE(text.find("restored (160x120)"), std::string::npos) << text;

    const fs::path offscreen = dir / "offscreen.png";
    ASSERT_EQ(runCommand(std::string(TEXEL_RENDER_EXE) +
                         " quad --width 160 --height 120 -o " + offscreen.string()),
              0);
    ASSERT_TRUE(fs::exists(shot)) << text;
    const texel::ImageData a = texel::loadImage(shot.string()),
                           b = texel::loadImage(offscreen.string());
    EXPECT_EQ(a.width, 160u);
    EXPECT_EQ(a.height, 120u);
    const texel::ImageDiff diff = texel::compareImages(a, b, 0.5 / 255.0);
    std::printf("[ measured ] the screenshot after the restore vs texel-render at 160x120: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

} // namespace
