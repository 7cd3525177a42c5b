#pragma once
// --timings of texel-render and texel-view: each pass's GPU time, the total, and a note when
// lavapipe's graphics timestamps make some of them approximate.
#include "engine/graph/gpu_timer.h"

#include <cstdio>
#include <string>
#include <vector>

namespace texel {

// `heading` names the frame ("of the last frame shown", "on DEVICE ..."); `approximateHint`
// ends the note on approximate times (what the tool offers instead), or is empty.
inline void printTimings(const std::vector<PassTiming>& timings, const std::string& heading,
                         const std::string& unavailable, const std::string& approximateHint) {
    if (timings.empty()) {
        std::printf("GPU timings: not available %s\n", unavailable.c_str());
        return;
    }
    double total = 0;
    bool approximate = false;
    std::printf("GPU time per pass %s:\n", heading.c_str());
    for (const PassTiming& t : timings) {
        std::printf("  %-32s %9.3f ms%s\n", t.name.c_str(), t.ms, t.approximate ? "  ~" : "");
        total += t.ms;
        approximate = approximate || t.approximate;
    }
    std::printf("  %-32s %9.3f ms\n", "total", total);
    if (approximate)
        std::printf(
            "  ~ approximate: lavapipe bins draws and rasterizes later, so graphics passes'\n"
            "    timestamps within one submit misattribute time%s\n",
            approximateHint.c_str());
}

} // namespace texel
