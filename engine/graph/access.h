#pragma once
// Every way a pass may use a resource, and the ONE table that maps each to its
// synchronization2 stage and access masks, image layout and required usage flags.
// Builder conveniences (sample, colorAttachment, storageWrite, ...) are thin names over this.
#include <vulkan/vulkan.h>

#include <string>

namespace texel {

enum class Access {
    SampledFragment,
    SampledVertex,
    SampledTessellationControl,
    SampledTessellationEvaluation,
    SampledGeometry,
    SampledCompute,
    StorageReadCompute,
    // Storage-image read from any graphics shader stage (vertex ... fragment).
    StorageReadGraphics,
    StorageWriteCompute,
    StorageReadWriteCompute,
    ColorAttachment,
    DepthAttachment, // depth test + write
    DepthRead,       // depth test only (read-only depth attachment)
    TransferSrc,
    TransferDst,
    VertexBuffer,
    IndexBuffer,
    IndirectBuffer,
    UniformGraphics,
    UniformCompute,
    StorageBufferReadCompute,
    StorageBufferWriteCompute,
    // Vertex, tessellation, geometry and fragment shaders (PRE_RASTERIZATION_SHADERS | FRAGMENT).
    StorageBufferReadGraphics,
    // Read-write (atomics) from the same stages: a graphics pass appending to a buffer.
    StorageBufferReadWriteGraphics,
    HostRead, // final state of a readback buffer
    Present,  // final state of a swapchain image
    Count
};

// One row of the usage table.
struct AccessInfo {
    const char* name;
    VkPipelineStageFlags2 stage;
    VkAccessFlags2 access;
    VkImageLayout layout; // UNDEFINED for buffer-only usages
    bool writes;
    bool images;  // valid on images
    bool buffers; // valid on buffers
    VkImageUsageFlags imageUsage;
    VkBufferUsageFlags bufferUsage;
};

const AccessInfo& accessInfo(Access access);
inline const char* accessName(Access access) {
    return accessInfo(access).name;
}

// The write bits of an access mask: only writes need an availability operation, so a barrier's
// source access is the previous writer's mask with its read bits dropped.
VkAccessFlags2 writeBits(VkAccessFlags2 access);

// Readable names of masks and layouts, for dump() and test failure messages.
const char* layoutName(VkImageLayout layout);
std::string stageNames(VkPipelineStageFlags2 stages);
std::string accessNames(VkAccessFlags2 access);

} // namespace texel
