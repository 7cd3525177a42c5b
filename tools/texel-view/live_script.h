#pragma once
// texel-view --script FILE: timed input, so a change can be shown, tested and turned into a
// documentation picture reproducibly. One step a line:
//
//   # comment
//   FRAME KEY=VALUE [KEY=VALUE ...]   a batch of live changes (FrameRenderer::apply)
//   FRAME key NAME                    a key press, as from the keyboard (h, f1, tab, 1, r, ...)
//   FRAME click X Y                   the left button pressed at window pixel (X, Y) at FRAME and
//                                     released at FRAME + 1: the panel gets it as a real click
//   FRAME click X Y DX DY             pressed at (X, Y) at FRAME, held and moved to (X + DX,
//                                     Y + DY) at FRAME + 1, released there at FRAME + 2: a drag
//                                     of a panel widget (a colour's channel, a drag field)
//   FRAME drag DX DY                  a left-drag of (DX, DY) pixels: the camera orbits
//   FRAME screenshot FILE.png         the frame as shown (panel included), written atomically
//   FRAME resize W H                  the window resized to W x H pixels (the swapchain follows)
//   FRAME minimize                    the window iconified (glfwIconifyWindow: the window
//                                     manager does it; the step waits up to 2 s for it). From
//                                     the next frame on the viewer waits, rendering nothing,
//                                     until the window is restored from outside; the swapchain
//                                     is then made again. Without a window manager: nothing
//   FRAME memory                      print the resident memory ("texel-view: frame N: resident
//                                     K kB"), for leak tests
//   FRAME frametime [FRAMES]          print the mean wall time of the last FRAMES frames (1 to
//                                     120, default 60; fewer when fewer were shown) and the
//                                     process's CPU time per frame since the last frametime
//   FRAME wait MS                     wait MS milliseconds (0 to 60000) before that frame: time
//                                     for something outside to happen (a scene file edited)
//   FRAME wait MS FILE                wait until FILE exists, MS milliseconds at most: the
//                                     outside says when it is done (a test creates FILE once
//                                     its edit is saved), so no margin of time is guessed
//   FRAME view final|hdr|depth        the debug view (debug_view_pass.h): the final picture, the
//   FRAME view shadow LAYER           HDR target, depth; a shadow-map layer; a draw's image
//   FRAME view image DRAW NAME LEVEL  ("texture" or an image parameter) at a mip level; a
//   FRAME view sat DRAW               draw's SAT, normalized
//
// FRAME counts shown frames from 0: the step happens just before that frame. KEY=VALUE is
// --set's syntax; items are separated by blanks, so a value holds none ([1,0.5,0], not
// [1, 0.5, 0]). Lines may come in any order; steps of one frame keep the file's order.
#include "tools/texel-view/debug_view_pass.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace texel {

enum class ScriptAction {
    Changes, Key, Click, Drag, Screenshot, Wait, Resize, Minimize, Memory, FrameTime, View
};

struct ScriptStep {
    uint32_t frame = 0;
    ScriptAction action = ScriptAction::Changes;
    std::vector<std::string> changes; // Changes: KEY=VALUE
    int key = 0;                      // Key: a GLFW key code
    // Click: the position; Drag: the motion; Wait: x ms; Resize: the size; FrameTime: x frames.
    double x = 0, y = 0;
    double dx = 0, dy = 0;            // Click: the motion while held (0 0: a plain click)
    std::filesystem::path file;       // Screenshot; Wait: the file waited for (or empty)
    DebugSource view;                 // View
    std::string where;                // "FILE:LINE", for messages
};

// InputError ("FILE:LINE: ...") for a malformed line, or a frame at or past `frames` when the
// window closes after that many (0: runs until closed). Screenshot paths are checked as outputs.
std::vector<ScriptStep> loadLiveScript(const std::filesystem::path& file, uint32_t frames);

// The GLFW key code of a key's script name ("a".."z", "0".."9", "tab", "space", "f1".."f12",
// "escape"),
// or -1.
int scriptKey(const std::string& name);

} // namespace texel
