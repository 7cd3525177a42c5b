#pragma once
// texel-view --script: the steps (live_script.h) due before each frame, taken in the file's
// order, with no frame in flight. A refused change or view ends the program (InputError naming
// the script's line); keys and clicks go where the keyboard's and the mouse's go.
#include "tools/texel-view/live_script.h"
#include "tools/texel-view/viewer_session.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace texel {

// What a frame's input (the script's steps, then the keys) asks of the frame loop beyond the
// changes it made itself.
struct FrameRequests {
    std::vector<int> keys;      // to handle (viewer_keys.h): the keyboard's, then the script's
    bool cameraChanged = false; // the renderer's camera changed: the orbit follows it
    bool resetCamera = false;   // the orbit goes back to the scene's camera
    bool stepOnce = false;      // render one frame while paused
};

class ScriptRunner {
  public:
    explicit ScriptRunner(const std::vector<ScriptStep>& steps);

    // Takes every step due before `frame`; screenshots join `shots` (of the next frame rendered).
    void takeSteps(ViewerSession& s, uint32_t frame, FrameRequests& requests,
                   std::vector<std::filesystem::path>& shots);
    // A scripted click into ImGui's frame: pressed at its frame, released at the next (or, when
    // it moves, moved while held at the next and released at the one after). Call
    // after ImGui's GLFW backend has begun the frame (it reads the real cursor and buttons) and
    // before ImGui::NewFrame.
    void pressClick(uint32_t frame);
    // Whether a step waits before `frame` (the scene file's and the shaders' watches then look
    // at once).
    bool waitsAt(uint32_t frame) const;
    // Whether a step is a frametime (the presenter then splits each frame's wait off its present).
    bool timesFrames() const;

  private:
    const std::vector<ScriptStep>& steps_;
    size_t next_ = 0; // steps_[next_] is the next step to take
    struct Click {
        float x, y, dx, dy;
    };
    std::optional<Click> click_; // pressed at clickFrame_, released one or two frames later
    uint32_t clickFrame_ = 0;
    double cpuAt_; // the process's CPU seconds at frame cpuFrame_ (frametime steps)
    uint32_t cpuFrame_ = 0;
};

} // namespace texel
