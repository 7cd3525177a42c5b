// texel-view in a real window under Xvfb on lavapipe, validation on: it must run clean and the
// frame it presents must equal texel-render's offscreen frame of the same scene and size
// (same passes; only the target differs: a swapchain image instead of a transient).
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

int runCommand(const std::string& command) {
    const int status = std::system((command + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Viewer, PresentsTheSameFrameAsTheOffscreenRenderer) {
    if (runCommand("command -v xvfb-run") != 0)
        GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = fs::temp_directory_path() / ("texel_viewer_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string size = " quad --width 96 --height 64 ";
    const std::string window = (dir / "window.png").string(),
                      offscreen = (dir / "offscreen.png").string();

    ASSERT_EQ(runCommand("xvfb-run -a -s '-screen 0 640x480x24' " TEXEL_VIEW_EXE + size +
                         "--validate --frames 3 --screenshot " + window),
              0)
        << "texel-view failed or the validation layer reported something";
    ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size + "--validate -o " + offscreen), 0);

    const texel::ImageData a = texel::loadImage(window), b = texel::loadImage(offscreen);
    const texel::ImageDiff diff = texel::compareImages(a, b, 0.5 / 255.0);
    std::printf("[ measured ] window vs offscreen: %s\n", texel::describe(diff).c_str());
    EXPECT_EQ(diff.maxAbs, 0.0);
    fs::remove_all(dir);
}

} // namespace
