// texel-view in a real window under Xvfb on lavapipe, validation on: it must run clean and the
// frame it presents must equal texel-render's offscreen frame of the same scene and size
// (same passes; only the target differs: a swapchain image instead of a transient).
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace texel::test;

TEST(Viewer, PresentsTheSameFrameAsTheOffscreenRenderer) {
    if (runCommand("command -v xvfb-run") != 0)
        GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = fs::temp_directory_path() / ("texel_viewer_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string size = " quad --width 96 --height 64 ";
    const std::string window = (dir / "window.png").string(),
                      offscreen = (dir / "offscreen.png").string();

    ASSERT_EQ(runInWindow(dir, size + "--no-panel --validate --frames 3 --screenshot " + window), 0)
        << "texel-view failed or the validation layer reported something";
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size + "--validate -o " + offscreen), 0);

    const texel::ImageData a = texel::loadImage(window), b = texel::loadImage(offscreen);
    const texel::ImageDiff diff = texel::compareImages(a, b, 0.5 / 255.0);
    std::printf("[ measured ] window vs offscreen: %s\n", texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// A script's frametime step splits a frame's wall time (issue 24): with a frametime in the
// script the presenter waits for the frame's fence before presenting, so the split has the
// rendering apart from the present, and the frame's own timestamps beside them.
TEST(Viewer, FrameTimeSplitsTheRenderingOffThePresent) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("frametime");
    const std::string script = (dir / "frametime.txt").string();
    std::ofstream(script) << "4 frametime\n8 frametime 4\n";
    ASSERT_EQ(runInWindow(dir, " quad --width 96 --height 64 --no-panel --validate --frames 9 "
                               "--script " + script),
              0)
        << readText(dir / "texel-view.err");
    const std::string out = readText(dir / "texel-view.out");
    const std::string line = out.substr(out.rfind("a frame:"));
    std::printf("[ measured ] %s", line.c_str());
    double rendering = -1, present = -1, stamps = -1;
    ASSERT_EQ(std::sscanf(after(line, "rendering ", ",").c_str(), "%lf", &rendering), 1) << line;
    ASSERT_EQ(std::sscanf(after(line, "present ", " ").c_str(), "%lf", &present), 1) << line;
    ASSERT_EQ(std::sscanf(after(line, "its timestamps ", " ").c_str(), "%lf", &stamps), 1)
        << line;
    EXPECT_GT(rendering, 0.0); // the fence was waited between submit and present
    EXPECT_GT(present, 0.0);
    EXPECT_GT(stamps, 0.0); // the frames' passes were timed
    fs::remove_all(dir);
}

// Live changes through --script (FrameRenderer::apply): a material value before frame 1, a
// technique before frame 2; the frame shown after them equals texel-render's frame of the scene
// with the same --set options.
TEST(Viewer, AScriptChangesAMaterialValueAndATechniqueLive) {
    if (runCommand("command -v xvfb-run") != 0)
        GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir =
        fs::temp_directory_path() / ("texel_viewer_script_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string script = (dir / "changes.txt").string();
    std::ofstream(script) << "# a value, then a technique\n"
                             "1 mesh.0.material.color=[1.0,0.5,0.25] material.ambient=0.4\n"
                             "2 mesh.0.material.technique=facets\n";
    const std::string size = " quad --width 96 --height 64 ";
    const std::string window = (dir / "window.png").string(),
                      offscreen = (dir / "offscreen.png").string();
    ASSERT_EQ(
        runInWindow(dir, size + "--no-panel --validate --frames 4 --script " + script +
                             " --screenshot " + window),
        0)
        << "texel-view failed or the validation layer reported something";
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size +
                         "--set mesh.0.material.color=[1.0,0.5,0.25] --set material.ambient=0.4 "
                         "--set mesh.0.material.technique=facets --validate -o " + offscreen),
              0);
    const texel::ImageData a = texel::loadImage(window), b = texel::loadImage(offscreen);
    const texel::ImageDiff diff = texel::compareImages(a, b, 0.5 / 255.0);
    std::printf("[ measured ] window after the script vs offscreen with --set: %s\n",
                texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);

    // A refused change is an input error naming the script's line, and nothing is written.
    std::ofstream(script) << "1 mesh.0.material.ambient=2\n";
    const std::string refused = (dir / "refused.png").string();
    EXPECT_EQ(runInWindow(dir, size + "--frames 3 --script " + script + " --screenshot " + refused),
              2);
    EXPECT_FALSE(fs::exists(refused));
    fs::remove_all(dir);
}

// The built-in scenes, as texel-render --list names them (every one, also those added later).
std::vector<std::string> builtInScenes(const fs::path& dir) {
    const fs::path list = dir / "list.txt";
    std::system((TEXEL_RENDER_EXE " --list > " + list.string() + " 2>/dev/null").c_str());
    std::istringstream lines(readText(list));
    std::vector<std::string> names;
    bool inScenes = false;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("built-in scenes", 0) == 0) inScenes = true;
        else if (inScenes && line.rfind("  ", 0) == 0 && line.find(' ', 2) == std::string::npos)
            names.push_back(line.substr(2));
        else if (inScenes && !line.empty() && line[0] != ' ')
            inScenes = false;
    }
    return names;
}

// Pixels reached the screen, for every built-in scene at 160x90 (28 of them: ~2 minutes, the
// issue asks for every one): the X screen read from outside
// (xwd -root, while the viewer is paused on frame 2), the viewer's own screenshot of that frame
// and texel-render's image are one picture. (Until the viewer showed the scene's camera as it is
// instead of rebuilding it from an orbit, 7 of these scenes differed in up to 136 pixels.)
// A scene of the shared assets is skipped where they are missing (texel-render exits 2).
TEST(Viewer, EveryBuiltInSceneReachesTheScreenAsTheOffscreenImage) {
    if (!haveScreenTools()) GTEST_SKIP() << "Xvfb or xwd not installed (Debian xvfb, x11-apps)";
    const fs::path dir = testDir("scenes");
    XvfbServer x(dir);
    ASSERT_TRUE(x.started()) << "Xvfb did not start";
    const std::vector<std::string> scenes = builtInScenes(dir);
    ASSERT_GE(scenes.size(), 20u) << "texel-render --list named too few scenes";
    for (const std::string& name : scenes) {
        const char* scene = name.c_str();
        const fs::path shot = dir / "shot.png", offscreen = dir / "offscreen.png";
        const int rendered = runCommand(std::string(TEXEL_RENDER_EXE " ") + scene +
                                        " --width 160 --height 90 -o " + offscreen.string());
        const char* source = std::getenv("TEXEL_SOURCE_DIR"); // set by ctest
        if (rendered == 2 &&
            !fs::is_directory(fs::path(source ? source : ".") / ".." / "shared" / "assets")) {
            std::printf("[ skipped  ] %s: texel-render exit 2, no ../shared/assets\n", scene);
            continue;
        }
        ASSERT_EQ(rendered, 0) << scene;
        const texel::ImageData screen = x.screenWhilePaused(
            {scene, "--width", "160", "--height", "90", "--no-panel"}, "", 2, shot);
        ASSERT_GT(screen.width, 0u) << scene << ": no screenshot, or xwd failed";
        const texel::ImageData frame = texel::loadImage(shot.string()),
                               render = texel::loadImage(offscreen.string());
        const texel::ImageDiff onScreen =
            texel::compareImages(windowOf(screen, frame), frame, 0.5 / 255.0);
        const texel::ImageDiff vsRender = texel::compareImages(frame, render, 0.5 / 255.0);
        std::printf("[ measured ] %-20s screen vs screenshot: %s; screenshot vs texel-render: %s\n",
                    scene, texel::describe(onScreen).c_str(), texel::describe(vsRender).c_str());
        EXPECT_EQ(onScreen.maxAbs, 0.0) << scene;
        EXPECT_EQ(vsRender.maxAbs, 0.0) << scene;
    }
    fs::remove_all(dir);
}

} // namespace
