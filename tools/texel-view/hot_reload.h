#pragma once
// Hot reload, between frames: the scene file changed on disk (scene_file_watch.h) and shader
// sources edited (shader_reload.h). Each is applied to the session or refused with its one line
// (stderr and the panel), and what was shown goes on showing.
#include "tools/texel-view/viewer_session.h"

#include <cstdint>

namespace texel {

// The scene file changed: live when it can be (the same meshes), else a new renderer; a file
// that does not load keeps the scene shown, with its error. True when the file was read again
// (the camera then follows the renderer's). `now`: look at the file now, not at the poll's
// interval (the script waited at this frame for an edit).
bool reloadSceneFile(ViewerSession& s, bool now);

// Shader sources edited: all that read the file compiled again, then the renderer and the
// viewer's own passes made again over them, keeping the camera; a compile error keeps them all
// (and their pipelines). `now`: look at the files now, not at the poll's interval (the script
// waited at this frame for an edit).
void reloadShaders(ViewerSession& s, uint32_t frame, bool now);

} // namespace texel
