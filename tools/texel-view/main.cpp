// texel-view: a window onto a texel scene (GLFW; lavapipe or a GPU). Drag with the left mouse
// button to orbit, scroll to zoom, Esc to quit; T and A and --script change it live.
#include "engine/core/error.h"
#include "engine/core/out_of_memory.h"
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/technique.h"
#include "tools/common/run_tool.h"
#include "tools/common/scene_options.h"
#include "tools/texel-view/viewer.h"

#include <cstdio>

int main(int argc, char** argv) {
    texel::SceneOptions scene;
    texel::ViewerOptions options;

    std::string script;
    CLI::App app{
        "texel-view: show a texel scene in a window; drag to orbit, scroll to zoom, Esc to quit.\n"
        "Live changes (no restart): T gives every mesh the next technique that takes it, A raises "
        "every material's ambient by 0.1; --script applies --set changes at given frames. Each "
        "change prints its kind (value, pipeline, image, technique) and its cost."};
    texel::addSceneOptions(app, scene);
    app.add_option("--frames", options.frames,
                   "close after this many frames (0 = run until closed)");
    app.add_option("--screenshot", options.screenshot,
                   "write the last frame shown to this PNG (needs --frames)");
    app.add_option("--script", script,
                   "live changes: a file of lines 'FRAME KEY=VALUE [KEY=VALUE ...]' (--set's "
                   "syntax, no blanks inside a value; '#' comments), each line one batch applied "
                   "just before frame FRAME (counted from 0); a refused change is an input error")
        ->check(texel::utf8Text());
    if (int code = texel::parseCommandLine(app, argc, argv, "texel-view"); code >= 0) return code;
    options.device = scene.device;
    options.validate = scene.validate;
    return texel::runTool("texel-view", [&] {
        if (!options.screenshot.empty() && options.frames == 0)
            throw texel::InputError("--screenshot needs --frames N (the frame to capture)");
        if (!options.screenshot.empty()) texel::checkImageOutputPath(options.screenshot);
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
