#pragma once
// The largest output.width and output.height a scene takes (scene_convert.cpp), which
// texel-render's and texel-view's --width and --height take too (tools/common/scene_options.h:
// checked there so that the error names the option typed, not the override it stands for).
#include <cstdint>

namespace texel {

inline constexpr uint32_t kMaxOutputSize = 16384;

} // namespace texel
