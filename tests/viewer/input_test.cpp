// Real X input (xdotool, through the XTEST extension of the test's own Xvfb) reaches the
// camera: a left-drag of 60 pixels turns the orbit by the documented 0.01 rad a pixel, also when
// the press, the motion and the release arrive in one event poll (the viewer waits while they are
// sent: a "fast drag", which was lost when the drag began at the position read after the poll),
// and the picture is texel-render's with the camera the viewer printed (C); and a slow drag, its
// motion spread over frames while the viewer runs, turns it by the same angle.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace {

using namespace texel::test;

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

// "KEY = [x, y, z]" in the n-th camera the viewer printed.
Vec3 printed(const std::string& out, const std::string& key, int n) {
    size_t at = 0;
    for (int i = 0; i <= n; ++i) {
        at = out.find("[camera]", at);
        if (at == std::string::npos) return {};
        at += 8;
    }
    std::string row = after(out.substr(at), key + " = [", "]");
    for (char& c : row)
        if (c == ',') c = ' ';
    std::istringstream in(row);
    Vec3 v;
    in >> v.x >> v.y >> v.z;
    return v;
}

TEST(ViewerInput, AFastDragTurnsTheCameraByTheDocumentedAngle) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0)
        GTEST_SKIP() << "Xvfb, xwd or xdotool not installed (Debian xvfb, x11-apps, xdotool)";
    const fs::path dir = testDir("drag");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const fs::path ready = dir / "ready.png", shot = dir / "after.png", out = dir / "out.txt",
                   script = dir / "drag.txt";
    std::ofstream(script) << "0 key c\n1 screenshot " << ready.string() << "\n2 wait 3000\n"
                          << "4 key c\n5 screenshot " << shot.string() << "\n";
    const pid_t view = spawn({TEXEL_VIEW_EXE, "quad", "--width", "160", "--height", "120",
                              "--no-panel", "--validate", "--frames", "6", "--script",
                              script.string()},
                             x.env(), {}, out);
    ASSERT_TRUE(waitForFile(ready)) << "texel-view did not start";
    // Press, 60 pixels right, release: all while the viewer waits, so one poll gets them all.
    const int sent = runCommand(x.env() + " xdotool mousemove 40 60 mousedown 1 mousemove 100 60 "
                                          "mouseup 1");
    const int code = exitCode(view);
    ASSERT_EQ(sent, 0);
    ASSERT_EQ(code, 0) << "texel-view failed or the validation layer reported something";

    const std::string text = readText(out);
    const Vec3 p0 = printed(text, "position", 0), p1 = printed(text, "position", 1),
               t = printed(text, "target", 1);
    const auto yaw = [&](Vec3 p) { return std::atan2(p.x - t.x, p.z - t.z); };
    const auto pitch = [&](Vec3 p) {
        const double dx = p.x - t.x, dy = p.y - t.y, dz = p.z - t.z;
        return std::asin(dy / std::sqrt(dx * dx + dy * dy + dz * dz));
    };
    const double turned = yaw(p1) - yaw(p0);
    std::printf("[ measured ] a 60-pixel fast drag turned the camera by %.6f rad (documented "
                "-0.6: 0.01 rad a pixel, dragging right turns the camera left), pitch %.6f -> "
                "%.6f\n",
                turned, pitch(p0), pitch(p1));
    EXPECT_NEAR(turned, -0.6, 1e-4) << text;
    EXPECT_NEAR(pitch(p1), pitch(p0), 1e-4);

    const Vec3 up = printed(text, "up", 1);
    char set[256];
    std::snprintf(set, sizeof set,
                  " --set camera.position=[%.9g,%.9g,%.9g] --set camera.up=[%.9g,%.9g,%.9g]", p1.x,
                  p1.y, p1.z, up.x, up.y, up.z);
    const fs::path offscreen = dir / "offscreen.png";
    ASSERT_EQ(runCommand(std::string(TEXEL_RENDER_EXE) + " quad --width 160 --height 120" + set +
                         " -o " + offscreen.string()),
              0);
    const texel::ImageDiff diff = texel::compareImages(texel::loadImage(shot.string()),
                                                       texel::loadImage(offscreen.string()),
                                                       0.5 / 255.0);
    std::printf("[ measured ] after the drag vs texel-render with the printed camera: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// The same 60 pixels as six 10-pixel moves 0.1 s apart while the viewer renders freely (each
// move in another event poll), then C and Esc as real keys: the same documented angle.
TEST(ViewerInput, ASlowDragTurnsTheCameraByTheSameAngle) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0)
        GTEST_SKIP() << "Xvfb, xwd or xdotool not installed (Debian xvfb, x11-apps, xdotool)";
    const fs::path dir = testDir("slowdrag");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const fs::path ready = dir / "ready.png", out = dir / "out.txt", script = dir / "drag.txt";
    std::ofstream(script) << "0 key c\n1 screenshot " << ready.string() << "\n";
    const pid_t view = spawn({TEXEL_VIEW_EXE, "quad", "--width", "160", "--height", "120",
                              "--no-panel", "--validate", "--script", script.string()},
                             x.env(), {}, out);
    ASSERT_TRUE(waitForFile(ready)) << "texel-view did not start";
    const int sent = runCommand(x.env() + " xdotool mousemove 40 60 mousedown 1 sleep 0.1 "
                                          "mousemove 50 60 sleep 0.1 mousemove 60 60 sleep 0.1 "
                                          "mousemove 70 60 sleep 0.1 mousemove 80 60 sleep 0.1 "
                                          "mousemove 90 60 sleep 0.1 mousemove 100 60 sleep 0.1 "
                                          "mouseup 1 sleep 0.5 key c sleep 0.5 key Escape");
    const int code = exitCode(view);
    ASSERT_EQ(sent, 0);
    ASSERT_EQ(code, 0) << "texel-view failed or the validation layer reported something";
    const std::string text = readText(out);
    const Vec3 p0 = printed(text, "position", 0), p1 = printed(text, "position", 1),
               t = printed(text, "target", 1);
    const auto yaw = [&](Vec3 p) { return std::atan2(p.x - t.x, p.z - t.z); };
    const double turned = yaw(p1) - yaw(p0);
    std::printf("[ measured ] a 60-pixel slow drag (6 moves, 0.1 s apart) turned the camera by "
                "%.6f rad (documented -0.6)\n",
                turned);
    EXPECT_NEAR(turned, -0.6, 1e-4) << text;
    fs::remove_all(dir);
}

// The window unmapped and mapped again from outside (xdotool: what a window manager does to
// minimize and restore; Xvfb has none to iconify it) and then resized from outside, all while
// the viewer renders: it keeps presenting with no validation message, and P's screenshot has the
// new size and texel-render's picture at it.
TEST(ViewerInput, UnmapMapAndAResizeFromOutsideKeepTheWindowRight) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0)
        GTEST_SKIP() << "Xvfb, xwd or xdotool not installed (Debian xvfb, x11-apps, xdotool)";
    const fs::path dir = testDir("unmap");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const fs::path scene = dir / "cube.toml", ready = dir / "ready.png", out = dir / "out.txt",
                   script = dir / "ready.txt";
    std::ofstream(scene) << "name = \"cube\"\n[camera]\nposition = [1.0, 1.5, 3.0]\n"
                            "target = [0.0, 0.0, 0.0]\n[[light]]\ndirection = [-1.0, -1.0, -0.5]\n"
                            "[[mesh]]\nshape = \"cube\"\n";
    std::ofstream(script) << "1 screenshot " << ready.string() << "\n";
    const pid_t view = spawn({TEXEL_VIEW_EXE, scene.string(), "--width", "160", "--height", "120",
                              "--no-panel", "--validate", "--script", script.string()},
                             x.env(), {}, out);
    ASSERT_TRUE(waitForFile(ready)) << "texel-view did not start";
    const std::string window = x.env() + " xdotool search --sync --name texel-view ";
    const int unmapped = runCommand(window + "windowunmap --sync"), slept1 = runCommand("sleep 1"),
              mapped = runCommand(window + "windowmap --sync"), slept2 = runCommand("sleep 1"),
              resized = runCommand(window + "windowsize --sync 200 150"),
              slept3 = runCommand("sleep 1");
    const int keys = runCommand(x.env() + " xdotool mousemove 50 50 key p sleep 1 key Escape");
    const int code = exitCode(view);
    EXPECT_EQ(unmapped + mapped + resized + slept1 + slept2 + slept3 + keys, 0);
    ASSERT_EQ(code, 0) << "texel-view failed or the validation layer reported something:\n"
                       << readText(out);
    const fs::path shot = dir / "cube-shot-1.png", offscreen = dir / "offscreen.png";
    ASSERT_TRUE(fs::exists(shot)) << readText(out);
    ASSERT_EQ(runCommand(std::string(TEXEL_RENDER_EXE) + " " + scene.string() +
                         " --width 200 --height 150 -o " + offscreen.string()),
              0);
    const texel::ImageData a = texel::loadImage(shot.string()),
                           b = texel::loadImage(offscreen.string());
    EXPECT_EQ(a.width, 200u);
    EXPECT_EQ(a.height, 150u);
    const texel::ImageDiff diff = texel::compareImages(a, b, 0.5 / 255.0);
    std::printf("[ measured ] after unmap, map and a resize to 200x150 from outside: %ux%u, vs "
                "texel-render at 200x150: %s\n",
                a.width, a.height, texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

} // namespace
