#pragma once
// The window's input as GLFW's callbacks deliver it while events are polled, kept for the frame
// loop: the orbit camera turned by a left-drag, panned by a right- or shift-drag and moved by
// the wheel, the keys pressed since the last frame, whether the window manager has iconified the
// window, and when the first input since the last frame came (--latency). Input the panel takes
// (a click on it, typing into it) does not also orbit or trigger a key.
#include "tools/texel-view/orbit_camera.h"

#include <vector>

struct GLFWwindow;

namespace texel {

// Now on the system clock, in seconds: comparable with another process's (a latency bench that
// stamps the X events it sends).
double wallSeconds();

struct Input {
    // Installs the callbacks on `window`, with this object as the window's user pointer: it must
    // stay where it is (no copies) while events are polled.
    Input(GLFWwindow* window, const Camera& start);
    Input(const Input&) = delete;
    Input& operator=(const Input&) = delete;

    OrbitCamera orbit;
    bool dragging = false;       // left button held: orbit
    bool shiftPanning = false;   // left button pressed with shift held: pan
    bool rightPanning = false;   // right button held: pan
    double lastX = 0, lastY = 0; // the cursor, as its callback last saw it
    std::vector<int> keys;       // keys pressed since the last frame
    double firstEvent = 0;       // wallSeconds() of the first input since the last frame, or 0
    bool iconified = false;      // minimized by the window manager (GLFW's iconify callback)
    void stamp() {
        if (firstEvent == 0) firstEvent = wallSeconds();
    }
};

} // namespace texel
