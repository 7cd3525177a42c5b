#pragma once
// Plain records a pass declares (ResourceUse) and the compile step produces (BarrierRecord,
// CompiledPass, Lifetime). They hold no Vulkan objects, so tests and dump() read them without
// a device; execute() turns BarrierRecords into VkImageMemoryBarrier2/VkBufferMemoryBarrier2.
#include "engine/graph/resource_desc.h"

#include <optional>
#include <string>
#include <vector>

namespace texel {

enum class PassKind { Graphics, Compute, Transfer };
const char* passKindName(PassKind kind);

enum class ResourceKind { Image, Buffer };

// How a graphics pass starts an attachment. The store op is always STORE (or NONE for
// read-only depth): what a pass renders is what later passes or sinks see.
struct AttachmentLoad {
    enum class Op { Clear, Load, DontCare };
    Op op = Op::DontCare;
    VkClearValue clear{};

    static AttachmentLoad clearColor(VkClearColorValue c) {
        AttachmentLoad l{Op::Clear};
        l.clear.color = c;
        return l;
    }
    static AttachmentLoad clearColor(float r, float g, float b, float a) {
        return clearColor(VkClearColorValue{{r, g, b, a}});
    }
    static AttachmentLoad clearDepth(float depth, uint32_t stencil = 0) {
        AttachmentLoad l{Op::Clear};
        l.clear.depthStencil = {depth, stencil};
        return l;
    }
    static AttachmentLoad load() { return {Op::Load}; }
    static AttachmentLoad dontCare() { return {Op::DontCare}; }
};

// One declaration made in a pass's setup.
struct ResourceUse {
    ResourceKind kind = ResourceKind::Image;
    uint32_t index = UINT32_MAX; // resource index (as given, may be out of range until validated)
    uint32_t graph = 0;          // graph serial carried by the handle
    uint32_t version = 0;        // version the handle named
    uint32_t newVersion = 0;     // version produced (== version for reads)
    Access access = Access::SampledFragment;
    Subresource range; // images only
    bool write = false;
    // Whether the previous contents matter: false only for writes that replace everything they
    // cover (clear / don't-care attachments, transfer and storage writes of the whole image).
    bool keepsPrevious = true;
    std::optional<AttachmentLoad> attachment; // color/depth attachment begun by the graph
};

// One barrier, in the terms of VkImageMemoryBarrier2 / VkBufferMemoryBarrier2.
struct BarrierRecord {
    ResourceKind kind = ResourceKind::Image;
    std::string resource; // name, for dump() and messages
    uint32_t index = 0;   // resource index
    Subresource range;    // images: resolved (no ALL); buffers: whole buffer
    VkPipelineStageFlags2 srcStage = 0;
    VkAccessFlags2 srcAccess = 0;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 dstStage = 0;
    VkAccessFlags2 dstAccess = 0;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;

    std::string describe() const; // one line, e.g. for dump() and test messages
};

// A pass that survived culling, in execution order.
struct CompiledPass {
    uint32_t declIndex = 0; // position in declaration order (addPass order)
    std::string name;
    PassKind kind = PassKind::Graphics;
    bool sideEffect = false;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE; // PassBuilder::frontFace
    std::optional<VkRect2D> scissor;                         // PassBuilder::scissor
    std::vector<ResourceUse> uses;
    std::vector<BarrierRecord> barriers; // recorded before the pass, as one vkCmdPipelineBarrier2
};

// First and last compiled-pass index that uses a resource (none = no kept pass uses it).
struct Lifetime {
    static constexpr uint32_t NONE = UINT32_MAX;
    uint32_t first = NONE, last = NONE;
    bool used() const { return first != NONE; }
};

} // namespace texel
