// compile() stage "barriers": per pass, the barriers that order it after earlier passes, derived
// subresource by subresource (each mip of each layer) from the rule in SyncState::apply, then
// merged back into ranges; plus the final barriers to the exported states.
#include "engine/graph/render_graph.h"

#include "engine/core/error.h"
#include "engine/graph/sync_state.h"

#include <map>

namespace texel {
namespace {

// One barrier per (mip, layer) before merging.
struct Piece {
    uint32_t mip, layer;
    SyncBarrier barrier;
};

BarrierRecord record(ResourceKind kind, const std::string& name, uint32_t index, Subresource range,
                     const SyncBarrier& b) {
    BarrierRecord r;
    r.kind = kind;
    r.resource = name;
    r.index = index;
    r.range = range;
    r.srcStage = b.srcStage;
    r.srcAccess = b.srcAccess;
    r.oldLayout = b.oldLayout;
    r.dstStage = b.dstStage;
    r.dstAccess = b.dstAccess;
    r.newLayout = b.newLayout;
    return r;
}

// Merges per-subresource pieces (sorted by mip, then layer) into as few ranges as possible:
// first runs of layers within a mip, then runs of mips with the same layer run.
void mergePieces(const std::vector<Piece>& pieces, const std::string& name, uint32_t index,
                 std::vector<BarrierRecord>& out) {
    std::vector<BarrierRecord> runs;
    for (const Piece& p : pieces) {
        if (!runs.empty()) {
            BarrierRecord& last = runs.back();
            const bool sameBarrier =
                last.srcStage == p.barrier.srcStage && last.srcAccess == p.barrier.srcAccess &&
                last.oldLayout == p.barrier.oldLayout && last.dstStage == p.barrier.dstStage &&
                last.dstAccess == p.barrier.dstAccess && last.newLayout == p.barrier.newLayout;
            if (sameBarrier && last.range.baseMip == p.mip &&
                last.range.baseLayer + last.range.layerCount == p.layer) {
                ++last.range.layerCount;
                continue;
            }
        }
        runs.push_back(record(ResourceKind::Image, name, index, {p.mip, 1, p.layer, 1}, p.barrier));
    }
    const size_t first = out.size();
    for (const BarrierRecord& run : runs) {
        bool merged = false;
        for (size_t i = first; i < out.size() && !merged; ++i) {
            BarrierRecord& o = out[i];
            if (o.range.baseMip + o.range.mipCount == run.range.baseMip &&
                o.range.baseLayer == run.range.baseLayer &&
                o.range.layerCount == run.range.layerCount && o.srcStage == run.srcStage &&
                o.srcAccess == run.srcAccess && o.oldLayout == run.oldLayout &&
                o.dstStage == run.dstStage && o.dstAccess == run.dstAccess &&
                o.newLayout == run.newLayout) {
                ++o.range.mipCount;
                merged = true;
            }
        }
        if (!merged) out.push_back(run);
    }
}

Subresource resolve(const Subresource& r, const ImageDesc& d) {
    return {r.baseMip, r.mipCount == Subresource::ALL ? d.mipLevels - r.baseMip : r.mipCount,
            r.baseLayer, r.layerCount == Subresource::ALL ? d.layers - r.baseLayer : r.layerCount};
}

void addUse(SyncUse& combined, const AccessInfo& info) {
    combined.stage |= info.stage;
    combined.access |= info.access;
    combined.layout = info.layout; // validate() made sure overlapping uses agree
    combined.writes = combined.writes || info.writes;
}

} // namespace

void RenderGraph::deriveBarriers() {
    // Per image: one SyncState per (mip, layer), index mip * layers + layer.
    std::vector<std::vector<SyncState>> imageStates(images_.size());
    for (size_t i = 0; i < images_.size(); ++i) {
        const ImageNode& image = images_[i];
        const SyncState start = image.imported
                                    ? SyncState::initial(image.initial.stage, image.initial.access,
                                                         image.initial.layout)
                                    : SyncState{};
        imageStates[i].assign(size_t(image.desc.mipLevels) * image.desc.layers, start);
    }
    std::vector<SyncState> bufferStates(buffers_.size());
    for (size_t i = 0; i < buffers_.size(); ++i)
        if (buffers_[i].imported)
            bufferStates[i] = SyncState::initial(
                buffers_[i].initial.stage, buffers_[i].initial.access, VK_IMAGE_LAYOUT_UNDEFINED);

    // Applies one pass's combined uses (keyed by resource, ordered so output is deterministic).
    auto apply = [&](const std::map<std::pair<uint32_t, uint32_t>, SyncUse>& imageUses,
                     const std::map<uint32_t, SyncUse>& bufferUses,
                     std::vector<BarrierRecord>& out) {
        uint32_t current = UINT32_MAX;
        std::vector<Piece> pieces;
        auto flush = [&] {
            if (current != UINT32_MAX) mergePieces(pieces, images_[current].name, current, out);
            pieces.clear();
        };
        for (const auto& [key, use] : imageUses) {
            const auto [image, sub] = key;
            if (image != current) {
                flush();
                current = image;
            }
            const uint32_t layers = images_[image].desc.layers;
            SyncBarrier b;
            if (imageStates[image][sub].apply(use, true, b))
                pieces.push_back({sub / layers, sub % layers, b});
        }
        flush();
        for (const auto& [buffer, use] : bufferUses) {
            SyncBarrier b;
            if (bufferStates[buffer].apply(use, false, b))
                out.push_back(
                    record(ResourceKind::Buffer, buffers_[buffer].name, buffer, {0, 1, 0, 1}, b));
        }
    };

    for (CompiledPass& pass : passes_) {
        std::map<std::pair<uint32_t, uint32_t>, SyncUse> imageUses;
        std::map<uint32_t, SyncUse> bufferUses;
        for (const ResourceUse& u : pass.uses) {
            const AccessInfo& info = accessInfo(u.access);
            if (u.kind == ResourceKind::Buffer) {
                addUse(bufferUses[u.index], info);
                continue;
            }
            const ImageDesc& d = images_[u.index].desc;
            const Subresource r = resolve(u.range, d);
            for (uint32_t m = r.baseMip; m < r.baseMip + r.mipCount; ++m)
                for (uint32_t l = r.baseLayer; l < r.baseLayer + r.layerCount; ++l)
                    addUse(imageUses[{u.index, m * d.layers + l}], info);
        }
        pass.barriers.clear();
        apply(imageUses, bufferUses, pass.barriers);
    }

    // Sinks: leave every exported resource in the state its consumer expects.
    std::map<std::pair<uint32_t, uint32_t>, SyncUse> imageUses;
    std::map<uint32_t, SyncUse> bufferUses;
    for (uint32_t i = 0; i < images_.size(); ++i) {
        if (!images_[i].versions.exported) continue;
        const AccessInfo& info = accessInfo(images_[i].versions.finalAccess);
        for (uint32_t s = 0; s < imageStates[i].size(); ++s)
            addUse(imageUses[{i, s}], info);
    }
    for (uint32_t i = 0; i < buffers_.size(); ++i)
        if (buffers_[i].versions.exported)
            addUse(bufferUses[i], accessInfo(buffers_[i].versions.finalAccess));
    finalBarriers_.clear();
    apply(imageUses, bufferUses, finalBarriers_);
}

std::string BarrierRecord::describe() const {
    std::string s = resource;
    if (kind == ResourceKind::Image) {
        s += " mips " + std::to_string(range.baseMip);
        if (range.mipCount > 1) s += ".." + std::to_string(range.baseMip + range.mipCount - 1);
        s += " layers " + std::to_string(range.baseLayer);
        if (range.layerCount > 1)
            s += ".." + std::to_string(range.baseLayer + range.layerCount - 1);
    }
    s += ": " + stageNames(srcStage) + "/" + accessNames(srcAccess);
    if (kind == ResourceKind::Image) s += std::string("/") + layoutName(oldLayout);
    s += " -> " + stageNames(dstStage) + "/" + accessNames(dstAccess);
    if (kind == ResourceKind::Image) s += std::string("/") + layoutName(newLayout);
    return s;
}

const char* passKindName(PassKind kind) {
    switch (kind) {
    case PassKind::Graphics:
        return "graphics";
    case PassKind::Compute:
        return "compute";
    case PassKind::Transfer:
        return "transfer";
    }
    return "?";
}

} // namespace texel
