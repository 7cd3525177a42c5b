#pragma once
// What texel-view's keys do, and the one-line reporting of every live change they (or the panel)
// make: applied through FrameRenderer, or refused with the change's one line printed and shown,
// and nothing changed (only a --script change ends the program when refused).
#include "passes/frame/frame_renderer.h"
#include "tools/texel-view/viewer_panel.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace texel {

// "texel-view: WHAT: KIND change, N pipelines created, N upload graphs, T ms".
void printChange(const std::string& what, const ChangeResult& r);
std::string joined(const std::vector<std::string>& changes);

// A batch from a key or the panel; the refusal's line, or empty when applied.
std::string tryApply(FrameRenderer& renderer, const std::string& who,
                     const std::vector<std::string>& changes);
// A technique switch (technique_switch.h) of one mesh or (empty) all; the refusal's line or empty.
std::string trySwitch(FrameRenderer& renderer, const std::string& who,
                      std::optional<uint32_t> mesh, const std::string& technique);

// This process's resident memory, kB (/proc/self/statm).
uint64_t residentKilobytes();

// PATH/NAME-shot-N.png beside the scene file (the working folder for a built-in scene), the
// first N not taken.
std::filesystem::path nextScreenshotPath(const Scene& scene);

// What a key asks of the frame loop beyond the changes it made itself.
struct KeyEffects {
    bool screenshot = false;
    bool resetCamera = false;
    bool togglePause = false;
    bool step = false; // render one frame while paused
    bool toggleVsync = false;
};
// One key press (viewerKeys() lists them); `shown` is the camera on screen (C prints it).
KeyEffects handleKey(FrameRenderer& renderer, ViewerPanel& panel, GLFWwindow* window, int key,
                     const Camera& shown);

} // namespace texel
