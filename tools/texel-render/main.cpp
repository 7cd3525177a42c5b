// texel-render: renders a scene offscreen to PNG (display, sRGB) or EXR (linear HDR).
#include "engine/core/error.h"
#include "engine/scene/builtin_scenes.h"
#include "passes/technique.h"
#include "tools/texel-render/render_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace {

void printList() {
    std::printf("techniques:\n");
    for (const texel::TechniqueInfo& t : texel::techniques())
        std::printf("  %-16s %s\n", t.name.c_str(), t.description.c_str());
    std::printf("built-in scenes (use the name where a scene file would go):\n");
    for (const std::string& s : texel::builtinSceneNames()) std::printf("  %s\n", s.c_str());
}

} // namespace

int main(int argc, char** argv) {
    texel::RenderCommand cmd;
    bool list = false;
    uint32_t width = 0, height = 0;
    std::string technique;

    CLI::App app{"texel-render: render a texel scene offscreen (Vulkan; lavapipe when there is no GPU)"};
    app.add_option("scene", cmd.scene, "scene TOML file or built-in scene name (see --list)")
        ->capture_default_str();
    app.add_option("-o,--output", cmd.output, "output image: .png (sRGB display) or .exr (linear HDR)")
        ->capture_default_str();
    app.add_option("--width", width, "image width in pixels (overrides output.width)");
    app.add_option("--height", height, "image height in pixels (overrides output.height)");
    app.add_option("--technique", technique, "technique to render with (see --list)");
    app.add_option("--set", cmd.overrides,
                   "override a scene key: KEY=VALUE, e.g. camera.fov=40; material.KEY=V sets KEY on "
                   "every mesh's material (repeatable)");
    app.add_option("--device", cmd.device, "use the Vulkan device whose name contains NAME");
    app.add_flag("--validate", cmd.validate,
                 "enable the Khronos validation layer (with synchronization validation); exit 1 if it "
                 "reports anything");
    app.add_flag("--timings", cmd.timings, "print each pass's GPU time");
    app.add_flag("--exact-timings", cmd.exactTimings,
                 "like --timings, but submit each pass alone so graphics passes are timed exactly");
    app.add_flag("--dump-graph", cmd.dumpGraph, "print the compiled render graph");
    app.add_option("--graphviz", cmd.graphvizFile, "write the compiled render graph as graphviz dot to FILE");
    app.add_flag("--list", list, "list techniques and built-in scenes");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", app.help().c_str());
        return 0;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "texel-render: %s (see --help)\n", e.what());
        return 2;
    }
    if (list) {
        printList();
        return 0;
    }
    if (width) cmd.overrides.push_back("output.width=" + std::to_string(width));
    if (height) cmd.overrides.push_back("output.height=" + std::to_string(height));
    if (!technique.empty()) cmd.overrides.push_back("technique=\"" + technique + "\"");

    try {
        return texel::runRender(cmd);
    } catch (const texel::InputError& e) {
        std::fprintf(stderr, "texel-render: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "texel-render: %s\n", e.what());
        return 1;
    }
}
