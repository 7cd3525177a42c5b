#pragma once
// SyncState: what the graph knows about one subresource (one mip of one layer, or a whole
// buffer) between passes, and the rule that turns the next use into a barrier (or none).
// Internal to the graph's compile step; kept apart so the rule reads in one place.
#include <vulkan/vulkan.h>

#include <utility>
#include <vector>

namespace texel {

// A pass's combined use of one subresource (all its declarations OR-ed).
struct SyncUse {
    VkPipelineStageFlags2 stage = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
};

struct SyncBarrier {
    VkPipelineStageFlags2 srcStage = 0;
    VkAccessFlags2 srcAccess = 0;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 dstStage = 0;
    VkAccessFlags2 dstAccess = 0;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    friend bool operator==(const SyncBarrier&, const SyncBarrier&) = default;
};

struct SyncState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    // The last write (or layout transition): the stages to wait on to be ordered after it, and
    // its write access bits (0 after a transition: the device makes those writes available).
    bool hasWrite = false;
    VkPipelineStageFlags2 writeStage = 0;
    VkAccessFlags2 writeAccess = 0;
    // Stages that read since the last write; a later write or transition must wait for them.
    VkPipelineStageFlags2 readStages = 0;
    // (stage, access) pairs the last write has been made visible to.
    std::vector<std::pair<VkPipelineStageFlags2, VkAccessFlags2>> visible;

    // The state of an imported resource that `stage`/`access` last touched.
    static SyncState initial(VkPipelineStageFlags2 stage, VkAccessFlags2 access,
                             VkImageLayout layout);

    // Applies `use`; returns true and fills `barrier` if a barrier must precede it.
    // `hasLayout` = false for buffers (layouts ignored).
    bool apply(const SyncUse& use, bool hasLayout, SyncBarrier& barrier);

  private:
    bool visibleTo(VkPipelineStageFlags2 stage, VkAccessFlags2 access) const;
};

} // namespace texel
