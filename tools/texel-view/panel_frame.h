#pragma once
// The panel's part of a frame: ImGui's frame begun (with the script's click pressed into it),
// the panel drawn for the scene shown, and its edits applied. A batch of changes and a technique
// switch are live (a refused one is shown in red and changes nothing), "reload" reads the scene
// file at the next frame, and a built-in scene picked is shown with a new renderer.
#include "tools/texel-view/script_runner.h"
#include "tools/texel-view/viewer_session.h"

#include <cstdint>

namespace texel {

// Between ImGui's frames: ImGui::Render has run when it returns (the panel's draw data is ready
// for the overlay pass). What the edits ask of the camera joins `requests`.
void drawPanel(ViewerSession& s, ScriptRunner& script, uint32_t frame, FrameRequests& requests);

} // namespace texel
