// Shader hot reload in a real X window (Xvfb) on lavapipe, validation on: texel-view watches a
// copy of the source tree's shaders/ (--shaders); an edit of an include (common/frame.glsl, read
// by every surface shader) changes the next frames, and a broken edit is one error line on
// stderr (once) while the picture stays the one before.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/window_run.h"

#include <gtest/gtest.h>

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
                   kept = dir / "kept.png", script = dir / "script.txt";
    std::ofstream(script) << "2 screenshot " << before.string() << "\n3 wait 4000\n5 screenshot "
                          << edited.string() << "\n6 wait 4000\n8 screenshot " << kept.string()
                          << "\n";
    // The edits, from another thread, each after the screenshot before it is written (the
    // script waits at frames 3 and 6 for them).
    std::thread editor([&] {
        waitFor(before);
        saveAtomically(frameGlsl, red);
        waitFor(edited);
        saveAtomically(frameGlsl, broken);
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

} // namespace
