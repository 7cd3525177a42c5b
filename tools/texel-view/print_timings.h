#pragma once
// texel-view --timings: the last frame's GPU time per pass, printed at the end as texel-render
// prints them.
#include "engine/graph/gpu_timer.h"

#include <vector>

namespace texel {

// "not available" for no timings (no timestamp support, or no frame shown).
void printTimings(const std::vector<PassTiming>& timings);

} // namespace texel
