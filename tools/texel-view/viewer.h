#pragma once
// texel-view's window loop: each frame is one render graph (techniques, tonemap into the
// acquired swapchain image, the ImGui panel over it, exported for presentation), one submit,
// one present.
#include "engine/scene/scene.h"
#include "tools/texel-view/live_script.h"

#include <string>

namespace texel {

struct ViewerOptions {
    Scene scene;
    bool validate = false;
    std::string device;
    uint32_t frames = 0;    // stop after this many frames (0 = until closed)
    std::string screenshot; // write the last frame here (PNG) before exiting
    std::vector<ScriptStep> script; // --script: timed input (live_script.h)
    std::vector<std::string> overrides; // the command line's, for reloading the scene file
    bool noPanel = false;           // start with the panel hidden (F2 shows it)
    bool printWidgets = false;      // print the parameter widgets' rectangles once
    bool vsync = true;              // FIFO; off: mailbox or immediate (V switches)
    bool timings = false;           // print the last frame's GPU time per pass at the end
    // Print, for each frame that took real input (keys, a drag, the wheel), when the input's
    // callback ran and when that frame was done (its fence, after its present), on the system
    // clock: interaction latency (BENCHMARKS.md).
    bool latency = false;
    // Shader hot reload (shader_reload.h): the folder watched, or empty for none.
    std::string shaders;
};

// Returns the exit code (1 when --validate saw validation messages).
int runViewer(const ViewerOptions& options);

} // namespace texel
