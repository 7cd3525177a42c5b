// Shader hot reload in a real X window (Xvfb) on lavapipe, validation on: texel-view watches a
// copy of the source tree's shaders/ (--shaders); an edit of an include (common/frame.glsl, read
// by every surface shader) changes the next frames, and a broken edit is one error line on
// stderr (once) while the picture stays the one before.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace texel::test;

// Replaces `file` by `text` at once (a new file renamed over it), as editors save.
void saveAtomically(const fs::path& file, const std::string& text) {
    const fs::path temporary = file.string() + ".new";
    std::ofstream(temporary) << text;
    fs::rename(temporary, file);
}

// Tells the viewer's script ("FRAME wait MS FILE") that an edit is saved: it waits for this
// file, not for a margin of time that a loaded machine might overrun.
void markSaved(const fs::path& marker) {
    std::ofstream(marker) << "saved\n";
}

void waitFor(const fs::path& file) {
    for (int i = 0; i < 600 && !fs::exists(file); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

const uint8_t* centre(const texel::ImageData& img) {
    return img.data<uint8_t>() + (size_t(img.height / 2) * img.width + img.width / 2) * 4;
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(ViewerShaderReload, AnEditChangesTheFramesAndABrokenEditKeepsThePicture) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const char* source = std::getenv("TEXEL_SOURCE_DIR");
    ASSERT_NE(source, nullptr) << "TEXEL_SOURCE_DIR not set (ctest sets it)";
    const fs::path dir = testDir("shaderreload"), shaders = dir / "shaders";
    fs::copy(fs::path(source) / "shaders", shaders, fs::copy_options::recursive);
    const fs::path frameGlsl = shaders / "common" / "frame.glsl";
    const std::string original = readText(frameGlsl);
    const std::string signature = "vec4 frameOutput(vec3 radiance) {";
    ASSERT_NE(original.find(signature), std::string::npos) << "frame.glsl changed: fix this test";
    std::string red = original, broken = original;
    red.replace(red.find(signature), signature.size(),
                signature + "\n    return vec4(1.0, 0.0, 0.0, 1.0);");
    broken.replace(broken.find(signature), signature.size(), signature + "\n    not glsl;");

    const fs::path before = dir / "before.png", edited = dir / "edited.png",
                   kept = dir / "kept.png", script = dir / "script.txt",
                   redSaved = dir / "red-saved", brokenSaved = dir / "broken-saved";
    std::ofstream(script) << "2 screenshot " << before.string() << "\n3 wait 60000 "
                          << redSaved.string() << "\n5 screenshot " << edited.string()
                          << "\n6 wait 60000 " << brokenSaved.string() << "\n8 screenshot "
                          << kept.string() << "\n";
    // The edits, from another thread, each after the screenshot before it is written (the
    // script waits at frames 3 and 6 until the test says the edit is saved).
    std::thread editor([&] {
        waitFor(before);
        saveAtomically(frameGlsl, red);
        markSaved(redSaved);
        waitFor(edited);
        saveAtomically(frameGlsl, broken);
        markSaved(brokenSaved);
    });
    const int code = runInWindow(dir, " quad --width 96 --height 64 --no-panel --validate "
                                      "--frames 9 --shaders " +
                                          shaders.string() + " --script " + script.string());
    editor.join();
    const std::string out = readText(dir / "texel-view.out"),
                      err = readText(dir / "texel-view.err");
    ASSERT_EQ(code, 0) << err;
    ASSERT_NE(out.find("shaders reloaded"), std::string::npos) << out;
    std::printf("[ measured ] %s", out.substr(out.find("texel-view: frame"),
                                              out.find('\n', out.find("shaders reloaded")) + 1 -
                                                  out.find("texel-view: frame"))
                                       .c_str());
    std::printf("[ measured ] stderr: %s", err.c_str());

    const texel::ImageData a = texel::loadImage(before), b = texel::loadImage(edited),
                           c = texel::loadImage(kept);
    // The quad covers the centre: red after the edit, not before.
    EXPECT_FALSE(centre(a)[0] == 255 && centre(a)[1] == 0 && centre(a)[2] == 0);
    EXPECT_EQ(int(centre(b)[0]), 255);
    EXPECT_EQ(int(centre(b)[1]), 0);
    EXPECT_EQ(int(centre(b)[2]), 0);
    // The broken edit: one error line naming the shader, and the picture before it.
    EXPECT_EQ(count(err, "texel-view: shader "), 1u) << err;
    EXPECT_NE(err.find("previous pipelines keep rendering"), std::string::npos) << err;
    const texel::ImageDiff keptDiff = texel::compareImages(c, b, 0.5 / 255.0),
                           editDiff = texel::compareImages(b, a, 0.5 / 255.0);
    std::printf(
        "[ measured ] after the edit vs before: %s; after the broken edit vs the edit: %s\n",
        texel::describe(editDiff).c_str(), texel::describe(keptDiff).c_str());
    EXPECT_GT(editDiff.maxAbs, 0.0);
    EXPECT_EQ(keptDiff.maxAbs, 0.0);
    fs::remove_all(dir);
}

// The viewer's own pipelines follow a reload too: an edit of the panel's fragment shader
// (overlay/imgui.frag.glsl: every ImGui triangle opaque green) and of the debug view's
// (overlay/debug_view.frag.glsl: blue) changes the panel and the depth view at the next frame,
// in the same reload as the renderer's. The window is 480x120: the panel covers x 8-368, the
// depth view shows to its right.
TEST(ViewerShaderReload, TheViewersOwnPipelinesFollowAnEdit) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const char* source = std::getenv("TEXEL_SOURCE_DIR");
    ASSERT_NE(source, nullptr) << "TEXEL_SOURCE_DIR not set (ctest sets it)";
    const fs::path dir = testDir("viewerreload"), shaders = dir / "shaders";
    fs::copy(fs::path(source) / "shaders", shaders, fs::copy_options::recursive);
    const fs::path imgui = shaders / "overlay" / "imgui.frag.glsl",
                   debugView = shaders / "overlay" / "debug_view.frag.glsl";
    std::string green = readText(imgui), blue = readText(debugView);
    const std::string main = "void main() {";
    ASSERT_NE(green.find(main), std::string::npos) << "imgui.frag.glsl changed: fix this test";
    ASSERT_NE(blue.find(main), std::string::npos) << "debug_view.frag.glsl changed: fix this test";
    green.replace(green.find(main), main.size(),
                  main + "\n    outColor = vec4(0.0, 1.0, 0.0, 1.0);\n    return;");
    blue.replace(blue.find(main), main.size(),
                 main + "\n    outColor = vec4(0.0, 0.0, 1.0, 1.0);\n    return;");

    const fs::path before = dir / "before.png", edited = dir / "edited.png",
                   script = dir / "script.txt", saved = dir / "saved";
    std::ofstream(script) << "1 view depth\n2 screenshot " << before.string() << "\n3 wait 60000 "
                          << saved.string() << "\n5 screenshot " << edited.string() << "\n";
    std::thread editor([&] {
        waitFor(before);
        saveAtomically(imgui, green);
        saveAtomically(debugView, blue);
        markSaved(saved);
    });
    const int code = runInWindow(dir, " quad --width 480 --height 120 --validate --frames 6 "
                                      "--shaders " +
                                          shaders.string() + " --script " + script.string());
    editor.join();
    const std::string out = readText(dir / "texel-view.out"),
                      err = readText(dir / "texel-view.err");
    ASSERT_EQ(code, 0) << err;
    const size_t reload = out.find("shaders reloaded");
    ASSERT_NE(reload, std::string::npos) << out;
    const std::string line = out.substr(reload, out.find('\n', reload) - reload);
    std::printf("[ measured ] %s\n", line.c_str());
    EXPECT_NE(line.find("overlay/imgui.frag.glsl"), std::string::npos) << line;
    EXPECT_NE(line.find("overlay/debug_view.frag.glsl"), std::string::npos) << line;

    const texel::ImageData a = texel::loadImage(before), b = texel::loadImage(edited);
    const auto pixel = [](const texel::ImageData& img, uint32_t x, uint32_t y) {
        const uint8_t* p = img.data<uint8_t>() + (size_t(y) * img.width + x) * 4;
        return std::array<int, 3>{p[0], p[1], p[2]};
    };
    const std::array<int, 3> greenPixel{0, 255, 0}, bluePixel{0, 0, 255};
    std::printf("[ measured ] panel pixel (100, 60) before %d %d %d, after %d %d %d; depth view "
                "pixel (440, 60) before %d %d %d, after %d %d %d\n",
                pixel(a, 100, 60)[0], pixel(a, 100, 60)[1], pixel(a, 100, 60)[2],
                pixel(b, 100, 60)[0], pixel(b, 100, 60)[1], pixel(b, 100, 60)[2],
                pixel(a, 440, 60)[0], pixel(a, 440, 60)[1], pixel(a, 440, 60)[2],
                pixel(b, 440, 60)[0], pixel(b, 440, 60)[1], pixel(b, 440, 60)[2]);
    EXPECT_NE(pixel(a, 100, 60), greenPixel);
    EXPECT_EQ(pixel(b, 100, 60), greenPixel);
    EXPECT_NE(pixel(a, 440, 60), bluePixel);
    EXPECT_EQ(pixel(b, 440, 60), bluePixel);
    fs::remove_all(dir);
}

} // namespace

// The broken edit with the panel shown: its error is written at the top of the panel (in the
// panel's error colour, 255 110 90, where --print-widgets puts the "shader error" text), and the
// picture beside the panel (x 372 on, the panel covering x 8-368) stays the one before, exactly.
TEST(ViewerShaderReload, ABrokenEditShowsItsErrorInThePanel) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
    const char* source = std::getenv("TEXEL_SOURCE_DIR");
    ASSERT_NE(source, nullptr) << "TEXEL_SOURCE_DIR not set (ctest sets it)";
    const fs::path dir = testDir("shadererror"), shaders = dir / "shaders";
    fs::copy(fs::path(source) / "shaders", shaders, fs::copy_options::recursive);
    const fs::path frameGlsl = shaders / "common" / "frame.glsl";
    std::string broken = readText(frameGlsl);
    const std::string signature = "vec4 frameOutput(vec3 radiance) {";
    ASSERT_NE(broken.find(signature), std::string::npos) << "frame.glsl changed: fix this test";
    broken.replace(broken.find(signature), signature.size(), signature + "\n    not glsl;");

    const fs::path before = dir / "before.png", after = dir / "after.png",
                   script = dir / "script.txt", saved = dir / "saved";
    std::ofstream(script) << "2 screenshot " << before.string() << "\n3 wait 60000 "
                          << saved.string() << "\n5 screenshot " << after.string() << "\n";
    std::thread editor([&] {
        waitFor(before);
        saveAtomically(frameGlsl, broken);
        markSaved(saved);
    });
    const int code = runInWindow(dir, " quad --width 480 --height 160 --validate --frames 6 "
                                      "--print-widgets --shaders " +
                                          shaders.string() + " --script " + script.string());
    editor.join();
    const std::string out = readText(dir / "texel-view.out");
    ASSERT_EQ(code, 0) << readText(dir / "texel-view.err");
    const Rect text = widgetIn(out, "shader error");
    ASSERT_GT(text.w, 0) << "no shader error shown in the panel:\n" << out;

    const texel::ImageData a = texel::loadImage(before), b = texel::loadImage(after);
    const auto errorPixels = [&](const texel::ImageData& img) {
        return errorColourPixels(img, text);
    };
    const int beside = changedBeside(a, b, 372);
    std::printf("[ measured ] shader error text at %d,%d %dx%d: %d pixels of its colour before "
                "the edit, %d after; channels changed beside the panel: %d\n",
                text.x, text.y, text.w, text.h, errorPixels(a), errorPixels(b), beside);
    EXPECT_EQ(errorPixels(a), 0);
    EXPECT_GT(errorPixels(b), 20);
    EXPECT_EQ(beside, 0);
    fs::remove_all(dir);
}
