#include "engine/graph/sync_state.h"

#include "engine/graph/access.h"

#include <bit>

namespace texel {

SyncState SyncState::initial(VkPipelineStageFlags2 stage, VkAccessFlags2 access,
                             VkImageLayout layout) {
    SyncState s;
    s.layout = layout;
    if (writeBits(access) != 0) {
        // Imported right after a write: treat it as a write not yet made available.
        s.hasWrite = true;
        s.writeStage = stage;
        s.writeAccess = writeBits(access);
    } else {
        // Imported after reads (e.g. a texture exported as SampledFragment by an earlier graph):
        // only those reads have to finish before it is written again.
        s.readStages = stage;
    }
    return s;
}

bool SyncState::visibleTo(VkPipelineStageFlags2 stage, VkAccessFlags2 access) const {
    // Every stage bit of the use must be covered by one pair that also covers all its access bits.
    for (VkPipelineStageFlags2 rest = stage; rest != 0; rest &= rest - 1) {
        const VkPipelineStageFlags2 bit = rest & (~rest + 1);
        bool covered = false;
        for (const auto& [s, a] : visible)
            covered = covered || ((s & bit) && (access & ~a) == 0);
        if (!covered) return false;
    }
    return true;
}

// The rule (Vulkan spec, "Execution and memory dependencies"; the hazards in Themaister's
// "Yet another blog explaining Vulkan synchronization"):
//  - a layout change, or any write, must wait for the last write and every read since
//    (RAW/WAW/WAR). Reads since the last write were themselves ordered after it by a barrier
//    whose destination stage they are in (which also made the write available), so waiting on
//    the reads chains to the write and the source access is 0: write-after-read is an
//    execution dependency. With no reads since, the last write's bits are the source access.
//  - a read in the same layout needs a barrier only if the last write has not yet been made
//    visible to its stage and access (RAW). Otherwise none: read-after-read just adds its stage
//    to the readers a later write must wait for.
//  Layout transitions are writes the device makes available itself (spec: "writes performed
//  by a layout transition are automatically made available"), so after one only the chain
//  (its destination stage) and visibility for other stages remain.
bool SyncState::apply(const SyncUse& use, bool hasLayout, SyncBarrier& barrier) {
    const bool transition = hasLayout && use.layout != layout;
    bool needed = false;
    if (transition || use.writes) {
        barrier.srcStage = readStages != 0 ? readStages : writeStage;
        barrier.srcAccess = readStages != 0 ? 0 : writeAccess;
        needed = transition || barrier.srcStage != 0 || barrier.srcAccess != 0;
    } else if (hasWrite && !visibleTo(use.stage, use.access)) {
        barrier.srcStage = writeStage;
        barrier.srcAccess = writeAccess;
        needed = true;
    }
    if (needed) {
        barrier.oldLayout = hasLayout ? layout : VK_IMAGE_LAYOUT_UNDEFINED;
        barrier.newLayout = hasLayout ? use.layout : VK_IMAGE_LAYOUT_UNDEFINED;
        barrier.dstStage = use.stage;
        barrier.dstAccess = use.access;
    }

    if (use.writes) {
        hasWrite = true;
        writeStage = use.stage;
        writeAccess = writeBits(use.access);
        readStages = 0;
        visible.clear();
    } else if (transition) {
        hasWrite = true;
        writeStage = use.stage; // later barriers chain on the transition through this stage
        writeAccess = 0;
        readStages = use.stage;
        visible.assign(1, {use.stage, use.access});
    } else {
        // writeAccess stays: a reader in yet another stage gets its own barrier whose source
        // scope is the writer's stage, which does not chain through this one, so that barrier
        // must perform the availability operation again.
        if (needed) visible.emplace_back(use.stage, use.access);
        readStages |= use.stage;
    }
    if (hasLayout) layout = use.layout;
    return needed;
}

} // namespace texel
