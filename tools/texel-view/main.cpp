// texel-view: a window onto a texel scene (GLFW; lavapipe or a GPU). Drag with the left mouse
// button to orbit, scroll to zoom, Esc to quit.
#include "engine/core/error.h"
#include "engine/scene/scene_loader.h"
#include "passes/technique.h"
#include "tools/texel-view/viewer.h"

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    std::string scene = "default", technique;
    std::vector<std::string> overrides;
    uint32_t width = 0, height = 0;
    texel::ViewerOptions options;

    CLI::App app{"texel-view: show a texel scene in a window; drag to orbit, scroll to zoom, Esc to quit"};
    app.add_option("scene", scene, "scene TOML file or built-in scene name")->capture_default_str();
    app.add_option("--width", width, "window width (overrides output.width)");
    app.add_option("--height", height, "window height (overrides output.height)");
    app.add_option("--technique", technique, "technique to render with");
    app.add_option("--set", overrides, "override a scene key: KEY=VALUE (repeatable)");
    app.add_option("--device", options.device, "use the Vulkan device whose name contains NAME");
    app.add_flag("--validate", options.validate, "validation layer on; exit 1 if it reports anything");
    app.add_option("--frames", options.frames, "close after this many frames (0 = run until closed)");
    app.add_option("--screenshot", options.screenshot, "write the last frame shown to this PNG (needs --frames)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", app.help().c_str());
        return 0;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "texel-view: %s (see --help)\n", e.what());
        return 2;
    }
    if (width) overrides.push_back("output.width=" + std::to_string(width));
    if (height) overrides.push_back("output.height=" + std::to_string(height));
    if (!technique.empty()) overrides.push_back("technique=\"" + technique + "\"");
    try {
        if (!options.screenshot.empty() && options.frames == 0)
            throw texel::InputError("--screenshot needs --frames N (the frame to capture)");
        options.scene = texel::loadScene(scene, overrides);
        texel::findTechnique(options.scene.technique);
        return texel::runViewer(options);
    } catch (const texel::InputError& e) {
        std::fprintf(stderr, "texel-view: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "texel-view: %s\n", e.what());
        return 1;
    }
}
