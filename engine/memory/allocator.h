#pragma once
// A small device-memory sub-allocator (Debian 12 has no Vulkan memory-allocator library).
//
// Memory is reserved in large blocks per (memory type, resource kind) and handed out by a
// first-fit free list; freed ranges are merged with their neighbours and reused.
// bufferImageGranularity is respected by never mixing linear resources (buffers) and optimal
// images in one block, which is the simplest rule that is always correct. Requests larger than
// a block get a dedicated block of their own.
#include "engine/vk/context.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace texel {

// Where a resource's memory should live. HostVisible kinds are persistently mapped.
enum class MemoryUsage {
    DeviceLocal, // GPU-only
    Upload,      // host-visible, write-combined is fine (staging, uniforms)
    Readback,    // host-visible, cached preferred (reading results back)
};

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    std::byte* mapped = nullptr; // null unless host-visible
    uint32_t memoryType = 0;
    uint32_t block = 0;
    bool coherent = true;
    explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

struct MemoryStats {
    size_t blocks = 0;
    size_t allocations = 0;
    VkDeviceSize bytesReserved = 0; // device memory allocated from Vulkan
    VkDeviceSize bytesUsed = 0;     // handed out to resources (including alignment padding)
};

class Allocator {
  public:
    explicit Allocator(Context& context, VkDeviceSize blockSize = VkDeviceSize(64) << 20);
    ~Allocator();
    Allocator(const Allocator&) = delete;
    Allocator& operator=(const Allocator&) = delete;

    // `linear` = true for buffers and linear-tiling images, false for optimal images.
    Allocation allocate(const VkMemoryRequirements& requirements, MemoryUsage usage, bool linear,
                        const std::string& name);
    void free(Allocation& allocation);

    // Make host writes visible to the device / device writes visible to the host
    // (no-ops on coherent memory).
    void flush(const Allocation& allocation) const;
    void invalidate(const Allocation& allocation) const;

    MemoryStats stats() const;
    Context& context() const { return context_; }

  private:
    struct Range {
        VkDeviceSize offset, size;
    };
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        VkDeviceSize size = 0;
        uint32_t memoryType = 0;
        bool linear = false;
        bool dedicated = false;
        std::byte* mapped = nullptr;
        std::vector<Range> freeRanges; // sorted by offset, never adjacent
        size_t liveAllocations = 0;
    };

    uint32_t chooseMemoryType(uint32_t typeBits, MemoryUsage usage, const std::string& name) const;
    bool tryAllocate(Block& block, const VkMemoryRequirements& req, VkDeviceSize& offset);
    uint32_t createBlock(uint32_t memoryType, VkDeviceSize size, bool linear, bool dedicated,
                         const std::string& name);

    Context& context_;
    VkDeviceSize blockSize_;
    std::vector<Block> blocks_;
    MemoryStats stats_;
};

} // namespace texel
