// The keys of texel-view's list that the other viewer tests do not press, pressed by --script in
// a real X window (Xvfb) on lavapipe, validation on, and --timings: each does what the list
// (H / F1, README) says, as the viewer prints it. R puts back the scene's camera after a drag;
// Tab switches the selected mesh's technique and T every mesh's; V turns vsync off and on; G
// shows the HDR target; Space pauses and N renders one frame while paused; F12 writes a
// screenshot beside the scene file; --timings prints each pass's GPU time at the end. The key
// list (H) fits a small window.
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

using namespace texel::test;

TEST(ViewerKeys, EveryListedKeyDoesWhatItSays) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("keys");
    const fs::path scene = dir / "cube.toml", script = dir / "keys.txt";
    std::ofstream(scene) << "name = \"cube\"\n[camera]\nposition = [1.0, 1.5, 3.0]\n"
                            "target = [0.0, 0.0, 0.0]\n[[light]]\ndirection = [-1.0, -1.0, -0.5]\n"
                            "[[mesh]]\nshape = \"cube\"\n";
    // Space and N of one frame: paused, that frame rendered; N again at the next; Space resumes.
    std::ofstream(script) << "0 key c\n1 drag 50 0\n2 key c\n2 key r\n3 key c\n4 key tab\n"
                             "5 key t\n6 key v\n7 key v\n8 key g\n9 key space\n9 key n\n"
                             "10 key n\n11 key space\n11 key f12\n";
    ASSERT_EQ(runInWindow(dir, " " + scene.string() +
                                   " --width 96 --height 64 --no-panel --validate --timings "
                                   "--frames 12 --script " + script.string()),
              0)
        << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");
    std::printf("[ measured ] %s", out.c_str());

    const std::string before = cameraTable(out, 0), dragged = cameraTable(out, 1), reset = cameraTable(out, 2);
    ASSERT_FALSE(reset.empty()) << out;
    EXPECT_NE(dragged, before) << "the drag did not move the camera";
    EXPECT_EQ(reset, before) << "R did not put back the scene's camera";
    EXPECT_NE(out.find("texel-view: Tab: mesh.0.material.technique="), std::string::npos);
    EXPECT_NE(out.find("texel-view: T: material.technique="), std::string::npos);
    EXPECT_NE(out.find("texel-view: vsync off (present mode "), std::string::npos);
    EXPECT_NE(out.find("texel-view: vsync on (present mode fifo)"), std::string::npos);
    EXPECT_NE(out.find("texel-view: view hdr"), std::string::npos);
    // The paused frames 9 and 10 were rendered by N (else the run would not have reached 12).
    EXPECT_NE(out.find("cube-shot-1.png (frame 11)"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "cube-shot-1.png"));
    EXPECT_NE(out.find("GPU time per pass of the last frame shown:"), std::string::npos);
    EXPECT_NE(out.find("  total "), std::string::npos);
    fs::remove_all(dir);
}

// H at the start in a 320x240 window: the key list (auto-sized) lies inside the window, where it
// used to be as wide as its longest line and ran off both sides.
TEST(ViewerKeys, TheKeyListFitsASmallWindow) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("keylist");
    const fs::path script = dir / "keys.txt", shot = dir / "keys.png";
    std::ofstream(script) << "0 key h\n4 screenshot " << shot.string() << "\n";
    ASSERT_EQ(runInWindow(dir, " quad --width 320 --height 240 --validate --frames 5 "
                               "--print-widgets --script " +
                                   script.string()),
              0)
        << readText(dir / "texel-view.err");
    const Rect keys = widget(dir / "texel-view.out", "keys window");
    std::printf("[ measured ] the key list at %d,%d, %dx%d in a 320x240 window\n", keys.x, keys.y,
                keys.w, keys.h);
    ASSERT_GT(keys.w, 0) << readText(dir / "texel-view.out");
    EXPECT_GE(keys.x, 0);
    EXPECT_GE(keys.y, 0);
    EXPECT_LE(keys.x + keys.w, 320);
    EXPECT_LE(keys.y + keys.h, 240);
    fs::remove_all(dir);
}

} // namespace
