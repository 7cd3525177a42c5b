// texel-view's panel, keys and --script input in a real X window (Xvfb) on lavapipe: a click on
// a panel slider changes the picture exactly as texel-render's --set of the value it printed;
// a number key switches the selected mesh's technique to that technique's offscreen picture;
// a script screenshot is the frame on the X screen (read back from outside with xwd); a bad
// script line is one error line and exit 2.
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"
#include "tests/viewer/xwd_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <thread>

namespace {

using namespace texel::test;

texel::ImageDiff diffOf(const std::string& a, const std::string& b) {
    return texel::compareImages(texel::loadImage(a), texel::loadImage(b), 0.5 / 255.0);
}

// The slider of the bump scene's height_scale, found where --print-widgets says it is, clicked
// by the script (pressed at frame 1, released at frame 2: ImGui's own hit test and slider
// mapping); the panel hidden (F2) before the screenshot.
TEST(ViewerPanel, AClickOnASliderChangesThePictureLikeSet) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("slider");
    const std::string size = " bump --width 200 --height 150 ";
    ASSERT_EQ(runInWindow(dir, size + "--frames 1 --print-widgets"), 0);
    std::istringstream layout(
        after(readText(dir / "texel-view.out"), "widget mesh.0.material.height_scale ", "\n"));
    int x = 0, y = 0, w = 0, h = 0;
    ASSERT_TRUE(layout >> x >> y >> w >> h) << "no height_scale widget printed";

    const std::string script = (dir / "click.txt").string(), window = (dir / "window.png").string();
    std::ofstream(script) << "1 click " << x + 20 << " " << y + h / 2 << "\n3 key f2\n4 screenshot "
                          << window << "\n";
    ASSERT_EQ(runInWindow(dir, size + "--validate --frames 5 --script " + script), 0)
        << readText(dir / "texel-view.err");
    const std::string value = after(readText(dir / "texel-view.out"),
                                    "panel: mesh.0.material.height_scale=", ":");
    ASSERT_FALSE(value.empty()) << "the click changed nothing:\n" << readText(dir / "texel-view.out");
    std::printf("[ measured ] the click at (%d, %d) set height_scale = %s\n", x + 20, y + h / 2,
                value.c_str());

    const std::string offscreen = (dir / "offscreen.png").string(),
                      before = (dir / "default.png").string();
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size + "--set mesh.0.material.height_scale=" + value +
                         " -o " + offscreen),
              0);
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size + "-o " + before), 0);
    const texel::ImageDiff same = diffOf(window, offscreen), changed = diffOf(before, offscreen);
    std::printf("[ measured ] window vs --set: %s; default vs --set: %s\n",
                texel::describe(same).c_str(), texel::describe(changed).c_str());
    EXPECT_EQ(same.maxAbs, 0.0);
    EXPECT_GT(changed.maxAbs, 0.0) << "the value chosen does not change the picture";
    fs::remove_all(dir);
}

// Key 2 gives the selected mesh (mesh 0) technique 2 of texel-render --list, facets.
TEST(ViewerPanel, ANumberKeySwitchesTheSelectedMeshsTechnique) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("key");
    const std::string size = " quad --width 96 --height 64 ";
    const std::string script = (dir / "keys.txt").string(), window = (dir / "window.png").string(),
                      offscreen = (dir / "offscreen.png").string();
    std::ofstream(script) << "1 key 2\n";
    ASSERT_EQ(runInWindow(dir, size + "--no-panel --validate --frames 3 --script " + script +
                                   " --screenshot " + window),
              0)
        << readText(dir / "texel-view.err");
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size + "--set mesh.0.material.technique=facets -o " +
                         offscreen),
              0);
    const texel::ImageDiff diff = diffOf(window, offscreen);
    std::printf("[ measured ] after key 2 vs texel-render with facets: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// The script takes a screenshot at frame 3 and pauses at frame 4 (Space), so frame 3 (the
// panel and its key list included) stays on the screen of the test's own Xvfb, read by xwd.
TEST(ViewerPanel, AScriptScreenshotIsTheFrameOnTheScreen) {
    if (!haveScreenTools()) GTEST_SKIP() << "Xvfb or xwd not installed (Debian xvfb, x11-apps)";
    const fs::path dir = testDir("screen");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const fs::path shot = dir / "shot.png";
    const texel::ImageData screen =
        x.screenWhilePaused({"default", "--width", "320", "--height", "200"}, "0 key h\n", 3, shot);
    ASSERT_GT(screen.width, 0u) << "texel-view wrote no screenshot, or xwd failed";
    const texel::ImageData frame = texel::loadImage(shot);
    const texel::ImageDiff diff = texel::compareImages(windowOf(screen, frame), frame, 0.5 / 255.0);
    std::printf("[ measured ] X screen (xwd -root) vs the script's screenshot: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// A small scene file: a bump-mapped sphere (domes) over a plane, lit by one light.
std::string bumpScene(const std::string& sphereMaterial) {
    return "name = \"switch\"\n[camera]\nposition = [0.0, 1.2, 3.0]\ntarget = [0.0, 0.0, 0.0]\n"
           "[[light]]\ndirection = [-1.0, -1.0, -0.5]\n"
           "[[mesh]]\nshape = \"sphere\"\n[mesh.material]\n" +
           sphereMaterial +
           "[[mesh]]\nshape = \"plane\"\nscale = [3.0, 3.0, 3.0]\ntranslate = [0.0, -1.0, 0.0]\n";
}

// Key 2 (facets) on a mesh whose file gives bump's own height keys: a --set of the technique
// alone is refused ('height' is not a facets key), the viewer's switch drops them, and the
// picture is the scene file with facets and without those keys.
TEST(ViewerPanel, SwitchingTechniqueDropsTheParametersTheNewOneDoesNotTake) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("switch");
    const fs::path bump = dir / "bump.toml", facets = dir / "facets.toml";
    std::ofstream(bump) << bumpScene(
        "technique = \"bump\"\nheight = \"dome\"\nheight_scale = 0.05\n");
    std::ofstream(facets) << bumpScene("technique = \"facets\"\n");
    const std::string size = " --width 96 --height 64 ";
    const std::string script = (dir / "keys.txt").string(), window = (dir / "window.png").string(),
                      offscreen = (dir / "offscreen.png").string();
    std::ofstream(script) << "1 key 2\n";
    ASSERT_EQ(runInWindow(dir, " " + bump.string() + size + "--no-panel --validate --frames 3 "
                                   "--script " + script + " --screenshot " + window),
              0)
        << readText(dir / "texel-view.err");
    EXPECT_NE(readText(dir / "texel-view.out").find("technique change"), std::string::npos)
        << readText(dir / "texel-view.out") << readText(dir / "texel-view.err");
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE " " + facets.string() + size + "-o " + offscreen), 0);
    const texel::ImageDiff diff = diffOf(window, offscreen);
    std::printf("[ measured ] bump switched to facets vs the facets scene file: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// The scene file edited while the viewer runs (the script waits at frame 3 until the test says
// the edit is saved, by creating a file: no margin of time to guess on a loaded machine): the
// next frame is texel-render's picture of the edited file.
TEST(ViewerPanel, AnEditedSceneFileIsReloaded) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("reload");
    const fs::path scene = dir / "scene.toml", edited = dir / "edited.toml";
    const std::string before = bumpScene("technique = \"bump\"\ncolor = [1.0, 1.0, 1.0]\n"),
                      after = bumpScene("technique = \"normal\"\ncolor = [1.0, 0.4, 0.2]\n");
    std::ofstream(scene) << before;
    std::ofstream(edited) << after;
    const std::string first = (dir / "first.png").string(), last = (dir / "last.png").string(),
                      script = (dir / "reload.txt").string(), saved = (dir / "saved").string();
    std::ofstream(script) << "2 screenshot " << first << "\n3 wait 60000 " << saved
                          << "\n4 screenshot " << last << "\n";
    // The edit, from another thread, as soon as the first screenshot is there; then `saved`.
    std::thread editor([&] {
        for (int i = 0; i < 600 && !fs::exists(first); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::ofstream(scene) << after;
        std::ofstream(saved) << "saved\n";
    });
    const int code = runInWindow(dir, " " + scene.string() + " --width 96 --height 64 --no-panel "
                                                             "--validate --frames 5 --script " +
                                          script);
    editor.join();
    ASSERT_EQ(code, 0) << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");
    ASSERT_NE(out.find("texel-view: reload"), std::string::npos) << "no reload:\n" << out;
    std::printf("[ measured ] %s", out.substr(out.find("texel-view: reload")).c_str());
    const std::string offscreen = (dir / "offscreen.png").string();
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE " " + edited.string() +
                         " --width 96 --height 64 -o " + offscreen),
              0);
    const texel::ImageDiff diff = diffOf(last, offscreen), changed = diffOf(first, offscreen);
    std::printf("[ measured ] after the reload vs texel-render of the edited file: %s; before: %s\n",
                texel::describe(diff).c_str(), texel::describe(changed).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    EXPECT_GT(changed.maxAbs, 0.0);
    fs::remove_all(dir);
}

// A broken edit of the scene file (a TOML syntax error) while the viewer runs, then a good one:
// the error is one line on stderr and written in the panel (its error colour where
// --print-widgets puts the "error" text) while the picture beside the panel (x 372 on) stays
// the one before; the good edit clears the error and the picture beside the panel is
// texel-render's of the edited file.
TEST(ViewerPanel, ABrokenSceneEditIsShownUntilTheFileIsFixed) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("brokenscene");
    const fs::path scene = dir / "scene.toml", edited = dir / "edited.toml";
    const std::string good = bumpScene("technique = \"bump\"\n"),
                      fixed = bumpScene("technique = \"normal\"\ncolor = [1.0, 0.4, 0.2]\n") +
                              "[output]\nbackground = [0.3, 0.5, 0.2]\n"; // seen beside the panel
    std::ofstream(scene) << good;
    std::ofstream(edited) << fixed;
    const fs::path before = dir / "before.png", broken = dir / "broken.png",
                   after = dir / "after.png", script = dir / "edit.txt",
                   brokenSaved = dir / "broken-saved", fixedSaved = dir / "fixed-saved";
    // The script waits at frames 3 and 6 until the test says each edit is saved.
    std::ofstream(script) << "2 screenshot " << before.string() << "\n3 wait 60000 "
                          << brokenSaved.string() << "\n5 screenshot " << broken.string()
                          << "\n6 wait 60000 " << fixedSaved.string() << "\n8 screenshot "
                          << after.string() << "\n";
    std::thread editor([&] {
        for (int i = 0; i < 600 && !fs::exists(before); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::ofstream(scene) << good << "shadow = [\n";
        std::ofstream(brokenSaved) << "saved\n";
        for (int i = 0; i < 600 && !fs::exists(broken); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::ofstream(scene) << fixed;
        std::ofstream(fixedSaved) << "saved\n";
    });
    const int code = runInWindow(dir, " " + scene.string() +
                                          " --width 480 --height 160 --validate --frames 9 "
                                          "--print-widgets --script " +
                                          script.string());
    editor.join();
    ASSERT_EQ(code, 0) << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out"),
                      err = readText(dir / "texel-view.err");
    std::printf("[ measured ] stderr: %s", err.c_str());
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("texel-view: reload: " + scene.string() + ":"), std::string::npos) << err;
    const Rect text = widgetIn(out, "error");
    ASSERT_GT(text.w, 0) << "no error shown in the panel:\n" << out;

    const fs::path offscreen = dir / "offscreen.png";
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE " " + edited.string() + " --width 480 --height 160 -o " +
                         offscreen.string()),
              0);
    const texel::ImageData a = texel::loadImage(before), b = texel::loadImage(broken),
                           c = texel::loadImage(after), d = texel::loadImage(offscreen);
    const int kept = changedBeside(a, b, 372), fixedVsRender = changedBeside(c, d, 372),
              changed = changedBeside(a, c, 372);
    std::printf("[ measured ] error text at %d,%d %dx%d: %d pixels of its colour before, %d with "
                "the broken file, %d after the fix; channels changed beside the panel: broken vs "
                "before %d, fixed vs texel-render of the fixed file %d, fixed vs before %d\n",
                text.x, text.y, text.w, text.h, errorColourPixels(a, text),
                errorColourPixels(b, text), errorColourPixels(c, text), kept, fixedVsRender,
                changed);
    EXPECT_EQ(errorColourPixels(a, text), 0);
    EXPECT_GT(errorColourPixels(b, text), 20);
    EXPECT_EQ(errorColourPixels(c, text), 0) << "the error stayed after the file was fixed";
    EXPECT_EQ(kept, 0);
    EXPECT_EQ(fixedVsRender, 0);
    EXPECT_GT(changed, 0);
    fs::remove_all(dir);
}

// A resize (the script's, as a window manager's would be) recreates the swapchain with no
// validation message, and the next screenshot has the new size and texel-render's picture at it.
TEST(ViewerPanel, AResizedWindowShowsTheSceneAtItsNewSize) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("resize");
    const std::string script = (dir / "resize.txt").string(), window = (dir / "window.png").string(),
                      offscreen = (dir / "offscreen.png").string();
    std::ofstream(script) << "1 resize 120 80\n4 screenshot " << window << "\n";
    ASSERT_EQ(runInWindow(dir, " quad --width 96 --height 64 --no-panel --validate --frames 5 "
                               "--script " + script),
              0)
        << readText(dir / "texel-view.err");
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE " quad --width 120 --height 80 -o " + offscreen), 0);
    const texel::ImageData shot = texel::loadImage(window);
    EXPECT_EQ(shot.width, 120u);
    EXPECT_EQ(shot.height, 80u);
    const texel::ImageDiff diff = diffOf(window, offscreen);
    std::printf("[ measured ] after the resize to 120x80 vs texel-render at 120x80: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// 1,000 frames with the panel open: the resident memory at the end within 5 % of frame 100's.
TEST(ViewerPanel, ResidentMemoryStaysFlatWithThePanelOpen) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("memory");
    const std::string script = (dir / "memory.txt").string();
    std::ofstream(script) << "0 key h\n100 memory\n999 memory\n";
    ASSERT_EQ(runInWindow(dir, " quad --width 160 --height 120 --frames 1000 --script " + script),
              0)
        << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");
    const std::string at100 = after(out, "frame 100: resident ", " "),
                      at999 = after(out, "frame 999: resident ", " ");
    ASSERT_FALSE(at100.empty() || at999.empty()) << out;
    const double a = std::stod(at100), b = std::stod(at999);
    std::printf("[ measured ] resident memory: frame 100 %.0f kB, frame 999 %.0f kB (%+.2f %%)\n",
                a, b, 100.0 * (b - a) / a);
    EXPECT_LE(b, a * 1.05);
    fs::remove_all(dir);
}

// The panel's scene picker, driven by clicks: open the Scene header, open the picker, pick
// `compose` (the fifth built-in scene); the frame is texel-render's compose. The header and the
// picker are found by --print-widgets; the list's rows by ImGui's combo layout (the popup below
// the picker, 8 px padding, a row of 13 px text + 4 px spacing), in a window tall enough for it
// (ImGui opens the list above the picker when it does not fit below).
TEST(ViewerPanel, TheScenePickerShowsABuiltInScene) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("picker");
    const std::string size = " --width 400 --height 720 ";
    const std::string script = (dir / "pick.txt").string(), window = (dir / "window.png").string();
    std::ofstream(script) << "0 key f2\n";
    ASSERT_EQ(runInWindow(dir, " quad" + size + "--frames 1 --print-widgets"), 0);
    const Rect header = widget(dir / "texel-view.out", "Scene header");
    ASSERT_GT(header.w, 0) << readText(dir / "texel-view.out");
    std::ofstream(script) << "1 click " << header.x + header.w / 2 << " " << header.y + header.h / 2
                          << "\n";
    ASSERT_EQ(runInWindow(dir, " quad" + size + "--frames 3 --print-widgets --script " + script),
              0);
    const Rect picker = widget(dir / "texel-view.out", "scene");
    ASSERT_GT(picker.w, 0) << readText(dir / "texel-view.out");
    const int composeRow = 4; // bump, bump-sphere, bump-teapot, bump-vs-displacement, compose
    std::ofstream(script) << "1 click " << header.x + header.w / 2 << " " << header.y + header.h / 2
                          << "\n3 click " << picker.x + picker.w / 2 << " "
                          << picker.y + picker.h / 2 << "\n7 click " << picker.x + 40 << " "
                          << picker.y + picker.h + 8 + 17 * composeRow + 8
                          << "\n9 key f2\n10 screenshot " << window << "\n";
    ASSERT_EQ(runInWindow(dir, " quad" + size + "--validate --frames 11 --script " + script), 0)
        << readText(dir / "texel-view.err");
    EXPECT_NE(readText(dir / "texel-view.out").find("panel: scene compose"), std::string::npos)
        << readText(dir / "texel-view.out");
    const std::string offscreen = (dir / "offscreen.png").string();
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE " compose" + size + "-o " + offscreen), 0);
    const texel::ImageDiff diff = diffOf(window, offscreen);
    std::printf("[ measured ] quad, then compose picked in the panel, vs texel-render compose: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// The debug view's depth (key G twice) of the quad scene: the plane faces the camera 3 units
// away, so every pixel of it has view depth 3 and shows 1 - ln(3 / near) / ln(far / near) (near
// and far as C printed them), sRGB-encoded; the background (depth 1, far) is black. Expected
// values computed here in double precision, within 1/255.
TEST(ViewerPanel, TheDepthViewShowsTheLinearizedDepth) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("depth");
    const std::string script = (dir / "view.txt").string(), shot = (dir / "depth.png").string();
    std::ofstream(script) << "1 key g\n2 key g\n3 key c\n3 screenshot " << shot << "\n";
    ASSERT_EQ(runInWindow(dir, " quad --width 100 --height 100 --no-panel --validate --frames 4 "
                               "--script " + script),
              0)
        << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");
    ASSERT_NE(out.find("texel-view: view depth"), std::string::npos) << out;
    const double near = std::stod(after(out, "near = ", "\n")),
                 far = std::stod(after(out, "far = ", "\n"));
    const double g = 1.0 - std::log(3.0 / near) / std::log(far / near);
    const double encoded = g <= 0.0031308 ? 12.92 * g : 1.055 * std::pow(g, 1 / 2.4) - 0.055;
    const texel::ImageData image = texel::loadImage(shot);
    const auto at = [&](uint32_t x, uint32_t y) {
        return image.data<uint8_t>()[(size_t(y) * image.width + x) * 4];
    };
    int worst = 0;
    for (uint32_t y = 30; y < 70; ++y) // inside the quad (the middle 80 % of the view)
        for (uint32_t x = 30; x < 70; ++x)
            worst = std::max(worst, std::abs(int(at(x, y)) - int(std::lround(encoded * 255))));
    std::printf("[ measured ] depth view of the quad: expected %.2f/255 (g = %.5f at depth 3, "
                "near %g, far %g), largest error %d/255; corner %d\n",
                encoded * 255, g, near, far, worst, int(at(1, 1)));
    EXPECT_LE(worst, 1);
    EXPECT_EQ(at(1, 1), 0);
    fs::remove_all(dir);
}

TEST(ViewerPanel, ABadScriptLineIsOneErrorLineAndExit2) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("bad");
    const std::string script = (dir / "bad.txt").string(), shot = (dir / "never.png").string();
    for (const char* line : {"1 jump 3", "1 key hyper", "1 click 10", "1 screenshot x.exr",
                             "9 key h", "1 resize 0 10", "1 wait -1", "1 wait 10 a b",
                             "1 memory now", "1 frametime 0"}) {
        std::ofstream(script) << "# line 2 is wrong\n" << line << "\n";
        EXPECT_EQ(runInWindow(dir, " quad --frames 3 --script " + script + " --screenshot " + shot),
                  2)
            << line;
        const std::string err = readText(dir / "texel-view.err");
        std::printf("[ measured ] '%s': %s", line, err.c_str());
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
        EXPECT_NE(err.find(script + ":2: "), std::string::npos) << err;
        EXPECT_FALSE(fs::exists(shot));
    }
    fs::remove_all(dir);
}

} // namespace
