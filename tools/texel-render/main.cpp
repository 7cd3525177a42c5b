// texel-render: renders a scene offscreen to PNG (display, sRGB) or EXR (linear HDR).
#include "engine/core/error.h"
#include "engine/scene/builtin_scenes.h"
#include "passes/technique.h"
#include "tools/common/print_list.h"
#include "tools/common/run_tool.h"
#include "tools/common/scene_options.h"
#include "tools/texel-render/mip_layout_command.h"
#include "tools/texel-render/render_command.h"

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "mip-layout") == 0)
        return texel::mipLayoutMain(argc, argv);
    texel::RenderCommand cmd;
    texel::SceneOptions scene;
    bool list = false;

    CLI::App app{
        "texel-render: render a texel scene offscreen (Vulkan; lavapipe when there is no GPU)"};
    texel::addSceneOptions(app, scene);
    app.add_option("-o,--output", cmd.output,
                   "output image: .png (sRGB display) or .exr (linear HDR)")
        ->capture_default_str();
    app.add_flag("--timings", cmd.timings, "print each pass's GPU time");
    app.add_flag("--exact-timings", cmd.exactTimings,
                 "like --timings, but submit each pass alone so graphics passes are timed exactly");
    app.add_flag("--dump-graph", cmd.dumpGraph, "print the compiled render graph");
    app.add_option("--graphviz", cmd.graphvizFile,
                   "write the compiled render graph as graphviz dot to FILE");
    app.add_option("--turntable", cmd.sequence.turntable,
                   "write N frames (OUT_0000.png ...) with the camera orbiting its target in N "
                   "equal steps about its up axis")
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--sweep", cmd.sequence.sweep,
                   "KEY=A:B:N: write N frames with the --set key KEY from A to B (both included), "
                   "e.g. material.height_scale=0:0.1:24");
    app.add_option("--frames", cmd.sequence.frames,
                   "I:J: of a --turntable or --sweep sequence, only frames I to J (both included, "
                   "from 0); a frame is the same file whichever run renders it");
    app.add_flag("--list", list, "list techniques and built-in scenes");
    if (int code = texel::parseCommandLine(app, argc, argv, "texel-render"); code >= 0) return code;
    if (list) {
        texel::printList();
        return 0;
    }
    cmd.scene = scene.scene;
    cmd.overrides = scene.overrides();
    cmd.device = scene.device;
    cmd.validate = scene.validate;

    return texel::runTool("texel-render", [&] { return texel::runRender(cmd); });
}
