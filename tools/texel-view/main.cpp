// texel-view: a window onto a texel scene (GLFW; lavapipe or a GPU) with an ImGui panel over
// every technique parameter; drag to orbit, right-drag to pan, scroll to zoom, H for the keys,
// Esc to quit.
#include "engine/core/error.h"
#include "engine/core/out_of_memory.h"
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/technique.h"
#include "tools/common/print_list.h"
#include "tools/common/run_tool.h"
#include "tools/common/scene_options.h"
#include "tools/texel-view/viewer.h"
#include "tools/texel-view/viewer_panel.h"

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
    texel::SceneOptions scene;
    texel::ViewerOptions options;

    std::string script;
    std::string about =
        "texel-view: show a texel scene in a window, with a panel of the selected mesh's "
        "technique and every parameter it declares, the lights, exposure and the GPU time of each "
        "pass. Every change is live (no restart) and prints its kind (value, pipeline, image, "
        "technique) and its cost.\nKeys:\n";
    for (const auto& [key, what] : texel::viewerKeys())
        about += "  " + key + std::string(key.size() < 10 ? 10 - key.size() : 1, ' ') + what + "\n";
    CLI::App app{about};
    texel::addSceneOptions(app, scene);
    app.add_option("--frames", options.frames,
                   "close after this many frames (0 = run until closed)");
    app.add_option("--screenshot", options.screenshot,
                   "write the last frame shown to this PNG (needs --frames)");
    app.add_option("--script", script,
                   "timed input: a file of lines 'FRAME KEY=VALUE [KEY=VALUE ...]' (--set's "
                   "syntax, no blanks inside a value: one batch of live changes), 'FRAME key "
                   "NAME', 'FRAME click X Y [DX DY]' (window pixels; the panel gets it; DX DY: "
                   "moved while held), 'FRAME drag DX DY', 'FRAME screenshot FILE.png', or "
                   "resize, minimize, wait, memory, frametime, view (README) ('#' comments), each "
                   "just before frame FRAME (counted from 0); a refused change is an input error")
        ->check(texel::utf8Text());
    std::string shaders = TEXEL_SHADER_SOURCE_DIR;
    app.add_option("--shaders", shaders,
                   "shader source folder watched for edits: a changed shader is compiled again "
                   "(glslang) and replaces the built-in SPIR-V; a compile error is shown and the "
                   "previous pipelines keep rendering (default: this build's source shaders/, "
                   "when it exists)")
        ->capture_default_str();
    bool noShaderReload = false;
    app.add_flag("--no-shader-reload", noShaderReload, "do not watch the shader sources");
    app.add_flag("--latency", options.latency,
                 "print each input's latency: when its callback ran and when the frame showing "
                 "it was done ('texel-view: latency: input at T, frame N done at T2: MS ms'), "
                 "system-clock seconds");
    bool list = false;
    app.add_flag("--list", list, "list techniques and built-in scenes");
    app.add_flag("--timings", options.timings,
                 "print each pass's GPU time of the last frame shown (as the panel shows them)");
    bool noVsync = false;
    app.add_flag("--no-vsync", noVsync,
                 "present without waiting for vertical sync (mailbox or immediate where the "
                 "surface offers them; V switches)");
    app.add_flag("--no-panel", options.noPanel, "start with the panel hidden (F2 shows it)");
    app.add_flag("--print-widgets", options.printWidgets,
                 "print each panel widget's rectangle the first time it is drawn ('texel-view: "
                 "widget KEY X Y W H', the panel window's as 'panel'), for scripted clicks, and "
                 "the part of the window the frame draws when it changes ('texel-view: frame "
                 "drawn in X Y W H' beside the docked panel, or 'drawn whole')");
    if (int code = texel::parseCommandLine(app, argc, argv, "texel-view"); code >= 0) return code;
    if (list) {
        texel::printList();
        return 0;
    }
    options.vsync = !noVsync;
    if (!noShaderReload) options.shaders = shaders;
    options.device = scene.device;
    options.validate = scene.validate;
    return texel::runTool("texel-view", [&] {
        if (!options.screenshot.empty() && options.frames == 0)
            throw texel::InputError("--screenshot needs --frames N (the frame to capture)");
        if (!options.screenshot.empty()) {
            texel::checkImageOutputPath(options.screenshot);
            // The window's pixels are 8-bit and display-encoded: an EXR would only clip them.
            if (std::filesystem::path(options.screenshot).extension() != ".png")
                throw texel::InputError("--screenshot " + options.screenshot +
                                        ": a screenshot is a PNG (the window's 8-bit pixels)");
        }
        // The default folder may be gone (an installed binary); a folder asked for must exist.
        if (!options.shaders.empty() && !std::filesystem::is_directory(options.shaders)) {
            if (shaders != TEXEL_SHADER_SOURCE_DIR)
                throw texel::InputError("--shaders " + shaders + ": not a folder");
            options.shaders.clear();
        }
        options.overrides = scene.overrides();
        options.scene = texel::duringStage("loading the scene " + scene.scene, [&] {
            return texel::loadScene(scene.scene, scene.overrides());
        });
        texel::checkTechniques(options.scene);
        // What a model file's loading generated or ignored (docs/scene.md, "glTF models").
        for (const std::string& note : options.scene.notes)
            std::fprintf(stderr, "texel-view: note: %s\n", texel::printable(note).c_str());
        if (!script.empty()) options.script = texel::loadLiveScript(script, options.frames);
        if (!options.screenshot.empty())
            texel::checkOutputsAreNotInputs({{"--screenshot", options.screenshot}},
                                            texel::sceneInputFiles(options.scene));
        // FrameRenderer names its own stages (uploading, pipelines); the rest is this one.
        return texel::duringStage("showing the scene in the window",
                                  [&] { return texel::runViewer(options); });
    });
}
