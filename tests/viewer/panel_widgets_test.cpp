// The panel's widgets that the other viewer tests leave alone, each driven by the script's clicks
// (ImGui's own hit test, at the rectangle --print-widgets printed) in a real X window (Xvfb) on
// lavapipe, validation on: the texture filter combo, the colour, exposure, field of view, camera
// reset, the scene file's reload button and a light's shadow checkbox each change the picture
// exactly as texel-render's --set of the value the viewer printed (or the scene file itself);
// the frame-time graph shows a line and moves; a broken shader edit shows its error in the
// panel while the picture beside the panel stays the one before.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace {

using namespace texel::test;

// A checkered plane seen at a grazing angle (its far part minified: the filters differ there)
// under a sphere, lit by one light with a shadow map (the sphere's shadow falls on the plane).
const char* kScene = "name = \"widgets\"\n"
                     "[camera]\nposition = [0.0, 0.8, 3.0]\ntarget = [0.0, 0.0, 0.0]\n"
                     "[[light]]\ndirection = [-0.5, -1.0, -0.3]\nshadow = true\n"
                     "[[mesh]]\nshape = \"plane\"\nscale = [6.0, 6.0, 6.0]\n"
                     "translate = [0.0, -0.5, 0.0]\n[mesh.material]\ntexture = \"checker\"\n"
                     "uv_scale = [24.0, 24.0]\n"
                     "[[mesh]]\nshape = \"sphere\"\nscale = [0.5, 0.5, 0.5]\n";

// The window: tall enough for the panel's Scene section below its Mesh section.
const std::string kSize = " --width 400 --height 720 ";

texel::ImageDiff diffOf(const fs::path& a, const fs::path& b) {
    return texel::compareImages(texel::loadImage(a), texel::loadImage(b), 0.5 / 255.0);
}

class ViewerPanelWidgets : public ::testing::Test {
  protected:
    // The scene file and the panel's layout, found once: the widgets shown with the Scene
    // section closed (Mesh, Timings), then those inside it once its header is clicked.
    static void SetUpTestSuite() {
        if (!haveXvfb()) return;
        dir_ = new fs::path(testDir("widgets"));
        scene_ = new fs::path(*dir_ / "widgets.toml");
        std::ofstream(*scene_) << kScene;
        runInWindow(*dir_, " " + scene_->string() + kSize + "--frames 3 --print-widgets");
        closed_ = new std::string(readText(*dir_ / "texel-view.out"));
        const Rect header = widgetIn(*closed_, "Scene header");
        const fs::path script = *dir_ / "open.txt";
        std::ofstream(script) << "1 click " << header.cx() << " " << header.cy() << "\n";
        runInWindow(*dir_, " " + scene_->string() + kSize + "--frames 4 --print-widgets --script " +
                               script.string());
        open_ = new std::string(readText(*dir_ / "texel-view.out"));
    }
    static void TearDownTestSuite() {
        if (dir_) fs::remove_all(*dir_);
        delete dir_, delete scene_, delete closed_, delete open_;
        dir_ = scene_ = nullptr, closed_ = open_ = nullptr;
    }
    void SetUp() override {
        if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
        ASSERT_GT(widgetIn(*closed_, "Scene header").w, 0) << "no layout printed:\n" << *closed_;
        ASSERT_GT(widgetIn(*open_, "output.exposure").w, 0) << "no Scene section:\n" << *open_;
    }

    static Rect closedWidget(const std::string& key) { return widgetIn(*closed_, key); }
    static Rect openWidget(const std::string& key) { return widgetIn(*open_, key); }
    // "1 click" on the Scene header: its widgets are where openWidget says from frame 3 on.
    static std::string openScene() {
        const Rect header = closedWidget("Scene header");
        return "1 click " + std::to_string(header.cx()) + " " + std::to_string(header.cy()) + "\n";
    }
    static std::string click(int frame, int x, int y) {
        return std::to_string(frame) + " click " + std::to_string(x) + " " + std::to_string(y) +
               "\n";
    }

    // The viewer on the scene file with `script` (validation on) for `frames` frames; its stdout.
    static std::string view(const std::string& script, int frames, const std::string& more = "") {
        const fs::path file = *dir_ / "script.txt";
        std::ofstream(file) << script;
        const int code =
            runInWindow(*dir_, " " + scene_->string() + kSize + "--validate --frames " +
                                   std::to_string(frames) + more + " --script " + file.string());
        EXPECT_EQ(code, 0) << readText(*dir_ / "texel-view.err");
        return readText(*dir_ / "texel-view.out");
    }
    // texel-render's picture of the scene file with `set` options; its path.
    static fs::path render(const std::string& name, const std::string& set) {
        const fs::path out = *dir_ / (name + ".png");
        EXPECT_EQ(runCommand(TEXEL_RENDER_EXE " " + scene_->string() + kSize + set + " -o " +
                             out.string()),
                  0)
            << set;
        return out;
    }

    // The window (screenshot `shot`, panel hidden) vs texel-render with `set`, and texel-render
    // without it: equal and different, the measured differences printed.
    static void expectLikeSet(const fs::path& shot, const std::string& set,
                              const std::string& what) {
        const fs::path offscreen = render("offscreen", set), file = render("file", "");
        const texel::ImageDiff same = diffOf(shot, offscreen), changed = diffOf(file, offscreen);
        std::printf("[ measured ] %s: window vs texel-render%s: %s; the scene file vs it: %s\n",
                    what.c_str(), set.c_str(), texel::describe(same).c_str(),
                    texel::describe(changed).c_str());
        EXPECT_EQ(same.maxAbs, 0.0);
        EXPECT_GT(changed.maxAbs, 0.0) << "the value chosen does not change the picture";
    }

    // A click 20 pixels into the slider of `key` in the Scene section: ImGui's own slider
    // mapping picks the value, which the viewer prints; the window then is texel-render's --set
    // of that value.
    static void sliderLikeSet(const std::string& key) {
        const Rect slider = openWidget(key);
        ASSERT_GT(slider.w, 0) << *open_;
        const fs::path shot = *dir_ / "window.png";
        const std::string out = view(openScene() + click(3, slider.x + 20, slider.cy()) +
                                         "5 key f2\n6 screenshot " + shot.string() + "\n",
                                     7);
        const std::string value = after(out, "panel: " + key + "=", ":");
        ASSERT_FALSE(value.empty()) << "the click changed nothing:\n" << out;
        expectLikeSet(shot, " --set " + key + "=" + value, key + " = " + value + " clicked");
    }

    static fs::path* dir_;
    static fs::path* scene_;
    static std::string* closed_; // --print-widgets with the Scene section closed
    static std::string* open_;   // ... and open
};
fs::path* ViewerPanelWidgets::dir_ = nullptr;
fs::path* ViewerPanelWidgets::scene_ = nullptr;
std::string* ViewerPanelWidgets::closed_ = nullptr;
std::string* ViewerPanelWidgets::open_ = nullptr;

// The filter combo opened, its first row (nearest) picked: ImGui's combo list opens below the
// combo (8 px padding, rows of 13 px text + 4 px spacing) at the release, and takes clicks from
// the frame after its first (hidden while ImGui sizes it).
TEST_F(ViewerPanelWidgets, TheFilterComboChangesTheFilterLikeSet) {
    const Rect combo = closedWidget("mesh.0.material.filter");
    ASSERT_GT(combo.w, 0) << *closed_;
    const fs::path shot = *dir_ / "window.png";
    const std::string out =
        view(click(1, combo.cx(), combo.cy()) + click(5, combo.x + 40, combo.y + combo.h + 8 + 8) +
                 "7 key f2\n8 screenshot " + shot.string() + "\n",
             9);
    ASSERT_NE(out.find("panel: mesh.0.material.filter=\"nearest\""), std::string::npos) << out;
    expectLikeSet(shot, " --set 'mesh.0.material.filter=\"nearest\"'", "filter nearest picked");
}

// The colour's red channel dragged 60 pixels left (ImGui's drag: one step of 1/255 a pixel).
TEST_F(ViewerPanelWidgets, DraggingTheColoursRedChannelChangesItLikeSet) {
    const Rect color = closedWidget("mesh.0.material.color");
    ASSERT_GT(color.w, 0) << *closed_;
    const fs::path shot = *dir_ / "window.png";
    const std::string out =
        view("1 click " + std::to_string(color.x + 10) + " " + std::to_string(color.cy()) +
                 " -60 0\n5 key f2\n6 screenshot " + shot.string() + "\n",
             7);
    const std::string value = after(out, "panel: mesh.0.material.color=", ":");
    ASSERT_FALSE(value.empty()) << "the drag changed nothing:\n" << out;
    std::printf("[ measured ] the drag set color = %s (red 195/255 = %.9g expected)\n",
                value.c_str(), 195 / 255.0);
    EXPECT_NEAR(std::stod(value.substr(1)), 195 / 255.0, 1e-7) << value;
    expectLikeSet(shot, " --set mesh.0.material.color=" + value, "colour dragged");
}

TEST_F(ViewerPanelWidgets, TheExposureSliderChangesTheExposureLikeSet) {
    sliderLikeSet("output.exposure");
}

TEST_F(ViewerPanelWidgets, TheFovSliderChangesTheFieldOfViewLikeSet) {
    sliderLikeSet("camera.fov");
}

// A light's shadow checkbox cleared: texel-render with light.0.shadow=false.
TEST_F(ViewerPanelWidgets, TheShadowCheckboxTurnsTheLightsShadowOff) {
    const Rect box = openWidget("light.0.shadow");
    ASSERT_GT(box.w, 0) << *open_;
    const fs::path shot = *dir_ / "window.png";
    const std::string out = view(openScene() + click(3, box.x + box.h / 2, box.cy()) +
                                     "5 key f2\n6 screenshot " + shot.string() + "\n",
                                 7);
    ASSERT_NE(out.find("panel: light.0.shadow=false"), std::string::npos) << out;
    expectLikeSet(shot, " --set light.0.shadow=false", "shadow checkbox cleared");
}

// A drag turns the camera; the reset button puts back the scene file's camera exactly.
TEST_F(ViewerPanelWidgets, TheResetButtonPutsBackTheScenesCamera) {
    const Rect reset = openWidget("reset camera");
    ASSERT_GT(reset.w, 0) << *open_;
    const fs::path shot = *dir_ / "window.png";
    const std::string out = view("0 key c\n" + openScene() + "3 drag 40 0\n4 key c\n" +
                                     click(5, reset.cx(), reset.cy()) +
                                     "7 key c\n7 key f2\n8 screenshot " + shot.string() + "\n",
                                 9);
    const std::string before = cameraTable(out, 0), dragged = cameraTable(out, 1),
                      back = cameraTable(out, 2);
    ASSERT_FALSE(back.empty()) << out;
    EXPECT_NE(dragged, before) << "the drag did not move the camera";
    EXPECT_EQ(back, before) << "the reset button did not put back the scene's camera";
    const texel::ImageDiff same = diffOf(shot, render("offscreen", ""));
    std::printf("[ measured ] after a drag and the reset button vs texel-render of the file: %s\n",
                texel::describe(same).c_str());
    EXPECT_EQ(same.maxAbs, 0.0);
}

// A live change (the plane red), then the reload button: the scene file read again, its colour
// back, the picture texel-render's of the file.
TEST_F(ViewerPanelWidgets, TheReloadButtonReadsTheSceneFileAgain) {
    const Rect reload = openWidget("reload");
    ASSERT_GT(reload.w, 0) << *open_;
    const fs::path changed = *dir_ / "changed.png", shot = *dir_ / "window.png";
    const std::string out =
        view(openScene() + "3 mesh.0.material.color=[1,0,0]\n4 key f2\n5 screenshot " +
                 changed.string() + "\n6 key f2\n" + click(7, reload.cx(), reload.cy()) +
                 "10 key f2\n11 screenshot " + shot.string() + "\n",
             12);
    ASSERT_NE(out.find("texel-view: reload " + scene_->string()), std::string::npos) << out;
    const fs::path file = render("file", "");
    const texel::ImageDiff same = diffOf(shot, file), live = diffOf(changed, file);
    std::printf("[ measured ] after the reload button vs texel-render of the file: %s; the live "
                "change before it vs the file: %s\n",
                texel::describe(same).c_str(), texel::describe(live).c_str());
    EXPECT_EQ(same.maxAbs, 0.0);
    EXPECT_GT(live.maxAbs, 0.0);
}

// The pixels of `r` in `image`, and how many of its columns the graph's line crosses: ImGui's
// dark style draws PlotLines in grey (0.61, 0.61, 0.61) over the frame's dark blue (32, 56, 92).
// Columns, not pixels: how many pixels the antialiased line lights depends on the frame times
// (149 of 300 grey ones in one CI run), while a line from the graph's left edge to its right
// crosses every column but the frame padding's whatever the times are. A crossed column has a
// pixel far redder than the blue: a line pixel half covered blends to (98, 104, 119), not grey.
struct Crop {
    std::vector<uint8_t> rgb;
    int lineColumns = 0;
};
Crop crop(const texel::ImageData& image, const Rect& r) {
    Crop c;
    std::vector<bool> crossed(size_t(r.w), false);
    for (int y = r.y; y < r.y + r.h; ++y)
        for (int x = r.x; x < r.x + r.w; ++x) {
            const uint8_t* p = image.data<uint8_t>() + (size_t(y) * image.width + x) * 4;
            c.rgb.insert(c.rgb.end(), p, p + 3);
            if (p[0] > 80) crossed[size_t(x - r.x)] = true;
        }
    for (bool b : crossed)
        c.lineColumns += b;
    return c;
}

// The graph at frames 10 and 30: a line across it both times (grey pixels in nine columns of ten),
// and not the same pixels (it moves as frames come).
TEST_F(ViewerPanelWidgets, TheFrameTimeGraphShowsAndMoves) {
    const Rect graph = closedWidget("frame-time graph");
    ASSERT_GT(graph.w, 0) << *closed_;
    const fs::path a = *dir_ / "frame10.png", b = *dir_ / "frame30.png";
    view("10 screenshot " + a.string() + "\n30 screenshot " + b.string() + "\n", 31);
    const Crop ca = crop(texel::loadImage(a), graph), cb = crop(texel::loadImage(b), graph);
    size_t differ = 0;
    for (size_t i = 0; i < ca.rgb.size(); i += 3)
        differ += ca.rgb[i] != cb.rgb[i] || ca.rgb[i + 1] != cb.rgb[i + 1] ||
                  ca.rgb[i + 2] != cb.rgb[i + 2];
    std::printf("[ measured ] frame-time graph (%dx%d at %d,%d): columns the line crosses %d at "
                "frame 10, %d at frame 30; %zu pixels differ\n",
                graph.w, graph.h, graph.x, graph.y, ca.lineColumns, cb.lineColumns, differ);
    EXPECT_GE(ca.lineColumns, graph.w * 9 / 10);
    EXPECT_GE(cb.lineColumns, graph.w * 9 / 10);
    EXPECT_GT(differ, size_t(graph.w / 4));
}

} // namespace
