#include "engine/graph/gpu_timer.h"

#include "engine/core/error.h"
#include "engine/vk/check.h"

namespace texel {

GpuTimer::GpuTimer(Context& context, uint32_t maxRegions)
    : context_(context), maxRegions_(maxRegions) {
    if (!context.features().timestamps) return;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * maxRegions;
    TEXEL_VK(vkCreateQueryPool(context.device(), &info, nullptr, &pool_));
    context.setName(VK_OBJECT_TYPE_QUERY_POOL, uint64_t(pool_), "render graph timestamps");
}

GpuTimer::~GpuTimer() {
    if (pool_) vkDestroyQueryPool(context_.device(), pool_, nullptr);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    regions_.clear();
    if (pool_) vkCmdResetQueryPool(cmd, pool_, 0, 2 * maxRegions_);
}

uint32_t GpuTimer::begin(VkCommandBuffer cmd, const std::string& name, bool approximate) {
    if (regions_.size() >= maxRegions_)
        throw Error("GpuTimer: more than " + std::to_string(maxRegions_) + " regions (at '" + name +
                    "')");
    const uint32_t slot = uint32_t(regions_.size());
    regions_.push_back({name, approximate});
    // ALL_COMMANDS: the timestamp is written once all earlier commands have finished, so the
    // region measures this pass's work and not what was still in flight before it.
    if (pool_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 2 * slot);
    return slot;
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t slot) {
    if (slot >= regions_.size()) throw Error("GpuTimer: end() of a region that was not begun");
    regions_[slot].ended = true;
    if (pool_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 2 * slot + 1);
}

void GpuTimer::overrideMs(uint32_t slot, double ms, bool approximate) {
    if (slot >= regions_.size()) throw Error("GpuTimer: overrideMs() of an unknown region");
    regions_[slot].overrideMs = ms;
    regions_[slot].approximate = approximate;
}

std::vector<PassTiming> GpuTimer::results() {
    std::vector<PassTiming> out;
    if (!pool_ || regions_.empty()) return out;
    std::vector<uint64_t> ticks(2 * regions_.size());
    TEXEL_VK(vkGetQueryPoolResults(context_.device(), pool_, 0, uint32_t(ticks.size()),
                                   ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double msPerTick = double(context_.features().timestampPeriodNs) * 1e-6;
    for (size_t i = 0; i < regions_.size(); ++i) {
        const Region& r = regions_[i];
        if (!r.ended) throw Error("GpuTimer: region '" + r.name + "' was never ended");
        const double ms = r.overrideMs >= 0.0 ? r.overrideMs
                                              : double(ticks[2 * i + 1] - ticks[2 * i]) * msPerTick;
        out.push_back({r.name, ms, r.approximate});
    }
    return out;
}

} // namespace texel
