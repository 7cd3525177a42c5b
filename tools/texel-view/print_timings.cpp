#include "tools/texel-view/print_timings.h"

#include <cstdio>

namespace texel {

void printTimings(const std::vector<PassTiming>& timings) {
    if (timings.empty()) {
        std::printf("GPU timings: not available (no timestamp support, or no frame shown)\n");
        return;
    }
    double total = 0;
    bool approximate = false;
    std::printf("GPU time per pass of the last frame shown:\n");
    for (const PassTiming& t : timings) {
        std::printf("  %-32s %9.3f ms%s\n", t.name.c_str(), t.ms, t.approximate ? "  ~" : "");
        total += t.ms;
        approximate = approximate || t.approximate;
    }
    std::printf("  %-32s %9.3f ms\n", "total", total);
    if (approximate)
        std::printf(
            "  ~ approximate: lavapipe bins draws and rasterizes later, so graphics passes'\n"
            "    timestamps within one submit misattribute time\n");
}

} // namespace texel
