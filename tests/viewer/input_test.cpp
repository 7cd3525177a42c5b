// Real X input (xdotool, through the XTEST extension of the test's own Xvfb) reaches the
// camera: a left-drag of 60 pixels turns the orbit by the documented angle (a drag across the
// window's width turns it 360 degrees, at any window size), also when
// the press, the motion and the release arrive in one event poll (the viewer waits while they are
// sent: a "fast drag", which was lost when the drag began at the position read after the poll),
// and the picture is texel-render's with the camera the viewer printed (C); and a slow drag, its
// motion spread over frames while the viewer runs, turns it by the same angle; a right-drag pans
// and the wheel zooms by their documented amounts.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// The first two cameras the viewer printed (C before and after a drag) and the orbit's turn
// between them about the second's target.
struct Orbit {
    Vec3 p0, p1, target;
    double yaw(Vec3 p) const { return std::atan2(p.x - target.x, p.z - target.z); }
    double pitch(Vec3 p) const {
        const double dx = p.x - target.x, dy = p.y - target.y, dz = p.z - target.z;
        return std::asin(dy / std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    // In (-pi, pi]: a turn is read from two atan2s.
    double turned() const { return std::remainder(yaw(p1) - yaw(p0), 2 * M_PI); }
};

Orbit orbitOf(const std::string& text) {
    return {printed(text, "position", 0), printed(text, "position", 1), printed(text, "target", 1)};
}

// A drag's run: whether texel-view showed frame 1 (its screenshot ready.png), xdotool's and the
// viewer's exit codes, and what the viewer printed.
struct DragRun {
    bool started = false;
    int sent = -1, code = -1;
    std::string text;
};

// The documented turn of a left-drag of `pixels` to the right in a window `width` wide: a drag
// across the width turns the camera 360 degrees, to the left (README, "texel-view").
double documentedTurn(double pixels, double width) {
    return -2 * M_PI * pixels / width;
}

// texel-view on the quad at `width` x `height` (160x120 unless given), validation on, in x's
// screen with `options` and `script` (which must write dir/ready.png at frame 1); once that
// frame is shown, `xdotool` drives it, dir/sent is created once the X server has taken all of
// its input (a script may wait for it), then the viewer is waited for.
DragRun runDrag(XvfbServer& x, const fs::path& dir, const std::vector<std::string>& options,
                const std::string& script, const std::string& xdotool, int width = 160,
                int height = 120) {
    const fs::path ready = dir / "ready.png", out = dir / "out.txt", file = dir / "drag.txt",
                   sent = dir / "sent";
    std::ofstream(file) << script;
    fs::remove(ready);
    fs::remove(sent);
    std::vector<std::string> args = {TEXEL_VIEW_EXE,        "quad",      "--width",
                                     std::to_string(width), "--height",  std::to_string(height),
                                     "--no-panel",          "--validate"};
    args.insert(args.end(), options.begin(), options.end());
    args.insert(args.end(), {"--script", file.string()});
    const pid_t view = spawn(args, x.env(), {}, out);
    DragRun run;
    run.started = waitForFile(ready);
    if (!run.started) { // what it printed, and whether it had ended, for the failure's message
        int status = 0;
        const bool ended = ::waitpid(view, &status, WNOHANG) == view;
        if (!ended) stop(view);
        run.text = readText(out) +
                   (ended ? "(texel-view had ended, wait status " + std::to_string(status) + ")"
                          : "(texel-view still running after a minute)");
        return run;
    }
    // getmouselocation last: its reply comes once the server has handled every request before
    // it, so the events are on their way to the viewer (the server flushes them with the reply).
    run.sent = runCommand(x.env() + " xdotool " + xdotool + " getmouselocation");
    std::ofstream(sent) << "sent\n";
    run.code = exitCode(view);
    run.text = readText(out);
    return run;
}

// runDrag with the camera printed (C) before and after `xdotool`'s input: frame 0 prints it and
// frame 1 shows dir/ready.png, the viewer waits at frame 2 until the input is sent (dir/sent),
// so that it arrives in one event poll, and frame 4 prints the camera again and frame 5 is
// dir/after.png.
DragRun runCameraDrag(XvfbServer& x, const fs::path& dir, const std::string& xdotool,
                      int width = 160, int height = 120) {
    return runDrag(x, dir, {"--frames", "6"},
                   "0 key c\n1 screenshot " + (dir / "ready.png").string() + "\n2 wait 60000 " +
                       (dir / "sent").string() + "\n" + "4 key c\n5 screenshot " +
                       (dir / "after.png").string() + "\n",
                   xdotool, width, height);
}

TEST(ViewerInput, AFastDragTurnsTheCameraByTheDocumentedAngle) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0)
        GTEST_SKIP() << "Xvfb, xwd or xdotool not installed (Debian xvfb, x11-apps, xdotool)";
    const fs::path dir = testDir("drag");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const fs::path shot = dir / "after.png";
    // Press, 60 pixels right, release: all while the viewer waits, so one poll gets them all.
    const DragRun run =
        runCameraDrag(x, dir, "mousemove 40 60 mousedown 1 mousemove 100 60 mouseup 1");
    ASSERT_TRUE(run.started) << "texel-view did not start:\n" << run.text;
    ASSERT_EQ(run.sent, 0);
    ASSERT_EQ(run.code, 0) << "texel-view failed or the validation layer reported something";

    const std::string& text = run.text;
    const Orbit orbit = orbitOf(text);
    const Vec3 p1 = orbit.p1;
    const double turned = orbit.turned();
    std::printf("[ measured ] a 60-pixel fast drag in a 160-pixel-wide window turned the camera "
                "by %.6f rad (documented %.6f: 360 degrees across the width, dragging right "
                "turns the camera left), pitch %.6f -> %.6f\n",
                turned, documentedTurn(60, 160), orbit.pitch(orbit.p0), orbit.pitch(p1));
    EXPECT_NEAR(turned, documentedTurn(60, 160), 1e-4) << text;
    EXPECT_NEAR(orbit.pitch(p1), orbit.pitch(orbit.p0), 1e-4);

    const Vec3 up = printed(text, "up", 1);
    char set[256];
    std::snprintf(set, sizeof set,
                  " --set camera.position=[%.9g,%.9g,%.9g] --set camera.up=[%.9g,%.9g,%.9g]", p1.x,
                  p1.y, p1.z, up.x, up.y, up.z);
    const fs::path offscreen = dir / "offscreen.png";
    ASSERT_EQ(runCommand(std::string(TEXEL_RENDER_EXE) + " quad --width 160 --height 120" + set +
                         " -o " + offscreen.string()),
              0);
    const texel::ImageDiff diff = texel::compareImages(
        texel::loadImage(shot.string()), texel::loadImage(offscreen.string()), 0.5 / 255.0);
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
    const DragRun run =
        runDrag(x, dir, {}, "0 key c\n1 screenshot " + (dir / "ready.png").string() + "\n",
                "mousemove 40 60 mousedown 1 sleep 0.1 mousemove 50 60 sleep 0.1 mousemove 60 60 "
                "sleep 0.1 mousemove 70 60 sleep 0.1 mousemove 80 60 sleep 0.1 mousemove 90 60 "
                "sleep 0.1 mousemove 100 60 sleep 0.1 mouseup 1 sleep 0.5 key c sleep 0.5 key "
                "Escape");
    ASSERT_TRUE(run.started) << "texel-view did not start:\n" << run.text;
    ASSERT_EQ(run.sent, 0);
    ASSERT_EQ(run.code, 0) << "texel-view failed or the validation layer reported something";
    const std::string& text = run.text;
    const double turned = orbitOf(text).turned();
    std::printf("[ measured ] a 60-pixel slow drag (6 moves, 0.1 s apart) turned the camera by "
                "%.6f rad (documented %.6f)\n",
                turned, documentedTurn(60, 160));
    EXPECT_NEAR(turned, documentedTurn(60, 160), 1e-4) << text;
    fs::remove_all(dir);
}

// A quarter of the window's width dragged at two window sizes (40 of 160 pixels, 80 of 320),
// and one wheel step at each: the same turn, the documented 90 degrees, and the same zoom (0.9x
// the distance a step), whatever the size.
TEST(ViewerInput, TheSameFractionOfTheWindowTurnsTheSameAngleAtAnySize) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0)
        GTEST_SKIP() << "Xvfb, xwd or xdotool not installed (Debian xvfb, x11-apps, xdotool)";
    const fs::path dir = testDir("dragsize");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    for (const int width : {160, 320}) {
        const int height = width * 3 / 4, from = width / 8, to = from + width / 4;
        const DragRun run =
            runCameraDrag(x, dir,
                          "mousemove " + std::to_string(from) + " " + std::to_string(height / 2) +
                              " mousedown 1 mousemove " + std::to_string(to) + " " +
                              std::to_string(height / 2) + " mouseup 1 click 4",
                          width, height);
        ASSERT_TRUE(run.started) << "texel-view did not start at " << width << ":\n" << run.text;
        ASSERT_EQ(run.sent, 0);
        ASSERT_EQ(run.code, 0) << "texel-view failed or the validation layer reported something";
        const Orbit orbit = orbitOf(run.text);
        const auto distance = [&](Vec3 p) {
            const Vec3 t = orbit.target;
            return std::sqrt((p.x - t.x) * (p.x - t.x) + (p.y - t.y) * (p.y - t.y) +
                             (p.z - t.z) * (p.z - t.z));
        };
        const double zoom = distance(orbit.p1) / distance(orbit.p0);
        std::printf("[ measured ] %dx%d: a drag of %d pixels (a quarter of the width) turned the "
                    "camera by %.6f rad (documented %.6f, -90 degrees); one wheel step: distance "
                    "x%.6f (documented 0.9)\n",
                    width, height, to - from, orbit.turned(), -M_PI / 2, zoom);
        EXPECT_NEAR(orbit.turned(), -M_PI / 2, 1e-4) << run.text;
        EXPECT_NEAR(zoom, 0.9, 1e-4) << run.text;
    }
    fs::remove_all(dir);
}

// A right-drag of 60 pixels and one wheel step up, sent as real X input while the viewer waits
// (one event poll): the target moves left by 60 pixels' worth at its depth (2 d tan(fov / 2) /
// height world units a pixel, the point under the cursor following it: orbit_camera.h), the
// camera with it, and the wheel brings the camera 0.9 times as far from the target; the frame is
// texel-render's with the camera C printed.
TEST(ViewerInput, ARightDragPansAndTheWheelZooms) {
    if (!haveScreenTools() || runCommand("command -v xdotool") != 0)
        GTEST_SKIP() << "Xvfb, xwd or xdotool not installed (Debian xvfb, x11-apps, xdotool)";
    const fs::path dir = testDir("pan");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const fs::path shot = dir / "after.png";
    const DragRun run =
        runCameraDrag(x, dir, "mousemove 40 60 mousedown 3 mousemove 100 60 mouseup 3 click 4");
    ASSERT_TRUE(run.started) << "texel-view did not start:\n" << run.text;
    ASSERT_EQ(run.sent, 0);
    ASSERT_EQ(run.code, 0) << "texel-view failed or the validation layer reported something";

    const std::string& text = run.text;
    const Vec3 p0 = printed(text, "position", 0), t0 = printed(text, "target", 0),
               p1 = printed(text, "position", 1), t1 = printed(text, "target", 1);
    const double fov = std::stod(after(text, "fov = ", "\n")) * M_PI / 180.0;
    const auto sub = [](Vec3 a, Vec3 b) { return Vec3{a.x - b.x, a.y - b.y, a.z - b.z}; };
    const auto length = [](Vec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); };
    const Vec3 d0 = sub(p0, t0), d1 = sub(p1, t1), moved = sub(t1, t0);
    // The view's right for the camera's yaw (it looks along -d0; up is +y).
    const double yaw = std::atan2(d0.x, d0.z);
    const Vec3 right{std::cos(yaw), 0, -std::sin(yaw)};
    const double expected = 60 * 2 * length(d0) * std::tan(fov / 2) / 120;
    const double along = -(moved.x * right.x + moved.y * right.y + moved.z * right.z);
    std::printf(
        "[ measured ] a 60-pixel right-drag moved the target %.6f to the left (expected "
        "%.6f), %.6f off that line; one wheel step: distance %.6f -> %.6f (expected x0.9)\n",
        along, expected,
        length(
            Vec3{moved.x + along * right.x, moved.y + along * right.y, moved.z + along * right.z}),
        length(d0), length(d1));
    EXPECT_NEAR(along, expected, 1e-4 * expected) << text;
    EXPECT_NEAR(length(Vec3{moved.x + along * right.x, moved.y + along * right.y,
                            moved.z + along * right.z}),
                0.0, 1e-4 * expected);
    EXPECT_NEAR(length(d1), 0.9 * length(d0), 1e-4 * length(d0));

    const Vec3 up = printed(text, "up", 1);
    char set[384];
    std::snprintf(set, sizeof set,
                  " --set camera.position=[%.9g,%.9g,%.9g] --set camera.target=[%.9g,%.9g,%.9g]"
                  " --set camera.up=[%.9g,%.9g,%.9g]",
                  p1.x, p1.y, p1.z, t1.x, t1.y, t1.z, up.x, up.y, up.z);
    const fs::path offscreen = dir / "offscreen.png";
    ASSERT_EQ(runCommand(std::string(TEXEL_RENDER_EXE) + " quad --width 160 --height 120" + set +
                         " -o " + offscreen.string()),
              0);
    const texel::ImageDiff diff = texel::compareImages(
        texel::loadImage(shot.string()), texel::loadImage(offscreen.string()), 0.5 / 255.0);
    std::printf("[ measured ] after the pan and zoom vs texel-render with the printed camera: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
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
