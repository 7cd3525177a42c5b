#pragma once
// texel-view --script FILE: live changes at given frames, so a change can be shown and tested
// without a panel. One batch a line:
//
//   # comment
//   FRAME KEY=VALUE [KEY=VALUE ...]
//
// FRAME counts shown frames from 0: the batch is applied (FrameRenderer::apply, one batch) just
// before that frame. KEY=VALUE is --set's syntax; items are separated by blanks, so a value
// holds none ([1,0.5,0], not [1, 0.5, 0]). Lines may come in any order; batches of one frame
// keep the file's order.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace texel {

struct ScriptStep {
    uint32_t frame = 0;
    std::vector<std::string> changes; // KEY=VALUE
    std::string where;                // "FILE:LINE", for messages
};

// InputError ("FILE:LINE: ...") for a malformed line, or a frame at or past `frames` when the
// window closes after that many (0: runs until closed).
std::vector<ScriptStep> loadLiveScript(const std::filesystem::path& file, uint32_t frames);

} // namespace texel
