// The frame beside texel-view's opaque docked panel (tools/texel-view/panel_cover.h): the main
// view draws only the part the panel leaves visible (a scissor), so the pixels there must be
// texel-render's, byte for byte, and the panel must hide everything under it.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"
#include "tools/texel-view/panel_cover.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

using namespace texel::test;

// The panel window's rectangle as --print-widgets printed it ("widget panel X Y W H").
struct PrintedRect {
    int x = 0, y = 0, w = 0, h = 0;
};
bool panelRect(const fs::path& dir, PrintedRect& r) {
    std::istringstream in(after(readText(dir / "texel-view.out"), "widget panel ", "\n"));
    return bool(in >> r.x >> r.y >> r.w >> r.h);
}

// 255 where x >= x0 (the columns compared), 0 elsewhere.
texel::ImageData columnsFrom(uint32_t x0, uint32_t width, uint32_t height) {
    texel::ImageData mask =
        texel::ImageData::make(width, height, 1, texel::PixelType::U8, texel::ColorSpace::Linear);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = x0; x < width; ++x)
            mask.data<uint8_t>()[size_t(y) * width + x] = 255;
    return mask;
}

TEST(PanelCover, TheVisibleAreaIsThePartBesideADockedPanel) {
    const VkExtent2D e{1280, 720};
    const auto left = texel::uncoveredArea({0, 0, 360, 720}, e);
    ASSERT_TRUE(left);
    EXPECT_EQ(left->offset.x, 359); // a pixel of overlap: no pixel neither drawn nor covered
    EXPECT_EQ(left->extent.width, 1280u - 359u);
    EXPECT_EQ(left->extent.height, 720u);
    const auto right = texel::uncoveredArea({1000.5f, -3, 1290, 725}, e);
    ASSERT_TRUE(right);
    EXPECT_EQ(right->offset.x, 0);
    EXPECT_EQ(right->extent.width, 1002u);
    const auto top = texel::uncoveredArea({0, 0, 1280, 100}, e);
    ASSERT_TRUE(top);
    EXPECT_EQ(top->offset.y, 99);
    EXPECT_EQ(top->extent.height, 720u - 99u);
    // Floating (an 8-pixel margin), shorter than the window, or covering all of it.
    EXPECT_FALSE(texel::uncoveredArea({8, 8, 368, 712}, e));
    EXPECT_FALSE(texel::uncoveredArea({0, 0, 360, 700}, e));
    const auto all = texel::uncoveredArea({0, 0, 1280, 720}, e);
    ASSERT_TRUE(all);
    EXPECT_EQ(all->extent.width * all->extent.height, 0u);
}

// With the panel open, the frame draws only beside it (the viewer says where), and the window
// there (2 columns after the panel's right edge on, past its border's anti-aliased fringe)
// equals texel-render's picture exactly: direct display (default) and a tonemapped scene whose
// mirror records a second view (mirror-plane). Hidden (F2), the frame is drawn whole again.
TEST(PanelCover, BesideThePanelTheWindowIsTexelRendersPicture) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    for (const std::string scene : {"default", "mirror-plane"}) {
        const fs::path dir = testDir("cover-" + scene);
        const std::string size = " " + scene + " --width 480 --height 160 ";
        const std::string window = (dir / "window.png").string(),
                          offscreen = (dir / "offscreen.png").string(),
                          script = (dir / "script.txt").string();
        std::ofstream(script) << "1 screenshot " << window << "\n2 key f2\n";
        ASSERT_EQ(
            runInWindow(dir, size + "--validate --frames 4 --print-widgets --script " + script), 0)
            << readText(dir / "texel-view.err");
        const std::string out = readText(dir / "texel-view.out");
        const size_t clipped = out.find("texel-view: frame drawn in 359 0 121 160\n"),
                     whole = out.find("texel-view: frame drawn whole\n");
        EXPECT_NE(clipped, std::string::npos) << out;
        EXPECT_NE(whole, std::string::npos) << "not drawn whole with the panel hidden:\n" << out;
        EXPECT_LT(clipped, whole);
        PrintedRect r;
        ASSERT_TRUE(panelRect(dir, r)) << "no panel rectangle printed";
        EXPECT_EQ(r.x, 0);
        EXPECT_EQ(r.y, 0);
        EXPECT_EQ(r.h, 160) << "the panel is not the window's height: nothing is clipped";
        ASSERT_EQ(runCommand(TEXEL_RENDER_EXE + size + "-o " + offscreen), 0);
        const texel::ImageData a = texel::loadImage(window), b = texel::loadImage(offscreen);
        const texel::ImageData mask = columnsFrom(uint32_t(r.x + r.w + 2), a.width, a.height);
        const texel::ImageDiff diff = texel::compareImages(a, b, 0.5 / 255.0, &mask);
        std::printf("[ measured ] %s: beside the panel (x >= %d) vs texel-render: %s\n",
                    scene.c_str(), r.x + r.w + 2, texel::describe(diff).c_str());
        EXPECT_GT(diff.pixelsCompared, 0u);
        EXPECT_EQ(diff.maxAbs, 0.0);
        fs::remove_all(dir);
    }
}

// Under the panel nothing of the scene shows: on a pure green background (what the frame
// leaves under the panel is its clear colour) no pixel of the panel's rectangle is green-tinted;
// ImGui's dark style has no green colour, and a panel letting 15 % through would tint them all.
TEST(PanelCover, ThePanelIsOpaque) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const fs::path dir = testDir("cover-opaque");
    const std::string window = (dir / "window.png").string();
    ASSERT_EQ(runInWindow(dir, " default --width 480 --height 160 --set "
                               "output.background=[0.0,1.0,0.0] --validate --frames 3 "
                               "--print-widgets --screenshot " +
                                   window),
              0)
        << readText(dir / "texel-view.err");
    PrintedRect r;
    ASSERT_TRUE(panelRect(dir, r)) << "no panel rectangle printed";
    const texel::ImageData shot = texel::loadImage(window);
    ASSERT_EQ(shot.type, texel::PixelType::U8);
    uint64_t green = 0, pixels = 0, outsideGreen = 0;
    for (uint32_t y = 0; y < shot.height; ++y)
        for (uint32_t x = 0; x < shot.width; ++x) {
            const uint8_t* p = shot.data<uint8_t>() + (size_t(y) * shot.width + x) * shot.channels;
            const bool tinted = p[1] > p[0] + 8 && p[1] > p[2] + 8;
            if (int(x) < r.x + r.w && int(y) < r.y + r.h) {
                ++pixels;
                green += tinted;
            } else {
                outsideGreen += tinted;
            }
        }
    std::printf("[ measured ] green-tinted pixels: %llu of %llu under the panel, %llu beside it\n",
                (unsigned long long)green, (unsigned long long)pixels,
                (unsigned long long)outsideGreen);
    EXPECT_GT(outsideGreen, 0u) << "the background is not green: the test shows nothing";
    EXPECT_EQ(green, 0u);
    fs::remove_all(dir);
}

} // namespace
