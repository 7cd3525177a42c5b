#pragma once
// GpuTimer: a timestamp query pool that times named regions of command buffers (the graph's
// passes) and reports milliseconds. Regions whose timestamps the device cannot attribute
// exactly (graphics work on lavapipe, which bins draws and rasterizes later) are flagged
// `approximate` by whoever opens them.
#include "engine/vk/context.h"

#include <string>
#include <vector>

namespace texel {

struct PassTiming {
    std::string name;
    double ms = 0.0;
    bool approximate = false;
};

class GpuTimer {
  public:
    explicit GpuTimer(Context& context, uint32_t maxRegions = 128);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    // False when the device has no timestamps; then every call below is a no-op.
    bool available() const { return pool_ != VK_NULL_HANDLE; }

    // Forget earlier regions and reset the queries (record before the first begin()).
    void reset(VkCommandBuffer cmd);
    // Opens a region; returns its slot for end(). Throws Error past maxRegions.
    uint32_t begin(VkCommandBuffer cmd, const std::string& name, bool approximate = false);
    void end(VkCommandBuffer cmd, uint32_t slot);
    // Replaces a region's time with one measured another way (e.g. a per-pass submit's wall time).
    void overrideMs(uint32_t slot, double ms, bool approximate);

    // Waits for the results of every region opened since reset(); call after the work finished.
    std::vector<PassTiming> results();

  private:
    Context& context_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    uint32_t maxRegions_;
    struct Region {
        std::string name;
        bool approximate;
        bool ended = false;
        double overrideMs = -1.0;
    };
    std::vector<Region> regions_;
};

} // namespace texel
