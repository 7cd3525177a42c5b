#include "engine/memory/allocator.h"

#include "engine/core/out_of_memory.h"
#include "engine/vk/check.h"

#include <algorithm>

namespace texel {
namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

} // namespace

Allocator::Allocator(Context& context, VkDeviceSize blockSize)
    : context_(context), blockSize_(blockSize) {}

Allocator::~Allocator() {
    for (Block& b : blocks_)
        if (b.memory) vkFreeMemory(context_.device(), b.memory, nullptr);
}

uint32_t Allocator::chooseMemoryType(uint32_t typeBits, MemoryUsage usage,
                                     const std::string& name) const {
    const VkPhysicalDeviceMemoryProperties& props = context_.memoryProperties();
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (usage) {
    case MemoryUsage::DeviceLocal:
        preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        break;
    case MemoryUsage::Upload:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUsage::Readback:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    int best = -1;
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags f = props.memoryTypes[i].propertyFlags;
        if (!(typeBits & (1u << i)) || (f & required) != required) continue;
        if (best < 0 || ((f & preferred) == preferred &&
                         (props.memoryTypes[best].propertyFlags & preferred) != preferred))
            best = int(i);
    }
    if (best < 0)
        throw Error(name + ": no Vulkan memory type fits (type bits " + std::to_string(typeBits) +
                    ")");
    return uint32_t(best);
}

uint32_t Allocator::createBlock(uint32_t memoryType, VkDeviceSize size, bool linear, bool dedicated,
                                const std::string& name) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = memoryType;
    Block block;
    block.size = size;
    block.memoryType = memoryType;
    block.linear = linear;
    block.dedicated = dedicated;
    const VkResult result = vkAllocateMemory(context_.device(), &info, nullptr, &block.memory);
    // Running out is the user's scene being too big for the device: say for what, and how much.
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw OutOfMemoryError(
            name + ": out of " + (result == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "device" : "host") +
            " memory allocating " + std::to_string((size + (1u << 20) - 1) >> 20) + " MiB (" +
            vkResultName(result) + ")");
    TEXEL_VK(result);
    const VkMemoryPropertyFlags flags =
        context_.memoryProperties().memoryTypes[memoryType].propertyFlags;
    if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void* ptr = nullptr;
        TEXEL_VK(vkMapMemory(context_.device(), block.memory, 0, VK_WHOLE_SIZE, 0, &ptr));
        block.mapped = static_cast<std::byte*>(ptr);
    }
    block.freeRanges.push_back({0, size});
    stats_.blocks++;
    stats_.bytesReserved += size;
    // Reuse a slot left by a freed dedicated block.
    for (uint32_t i = 0; i < blocks_.size(); ++i)
        if (!blocks_[i].memory) {
            blocks_[i] = std::move(block);
            return i;
        }
    blocks_.push_back(std::move(block));
    return uint32_t(blocks_.size() - 1);
}

bool Allocator::tryAllocate(Block& block, const VkMemoryRequirements& req, VkDeviceSize& offset) {
    for (size_t i = 0; i < block.freeRanges.size(); ++i) {
        Range& r = block.freeRanges[i];
        const VkDeviceSize start = alignUp(r.offset, req.alignment);
        const VkDeviceSize end = start + req.size;
        if (end > r.offset + r.size) continue;
        // Split the free range into the padding before and the rest after.
        const Range before{r.offset, start - r.offset};
        const Range after{end, r.offset + r.size - end};
        block.freeRanges.erase(block.freeRanges.begin() + long(i));
        if (after.size) block.freeRanges.insert(block.freeRanges.begin() + long(i), after);
        if (before.size) block.freeRanges.insert(block.freeRanges.begin() + long(i), before);
        offset = start;
        return true;
    }
    return false;
}

Allocation Allocator::allocate(const VkMemoryRequirements& req, MemoryUsage usage, bool linear,
                               const std::string& name) {
    const uint32_t type = chooseMemoryType(req.memoryTypeBits, usage, name);
    // Host-visible blocks are mapped whole, so keep non-coherent flushes atom-aligned.
    VkMemoryRequirements aligned = req;
    aligned.alignment = std::max(req.alignment, context_.features().nonCoherentAtomSize);

    Allocation a;
    a.memoryType = type;
    a.coherent = context_.memoryProperties().memoryTypes[type].propertyFlags &
                 VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    auto finish = [&](uint32_t blockIndex, VkDeviceSize offset) {
        Block& b = blocks_[blockIndex];
        b.liveAllocations++;
        a.memory = b.memory;
        a.offset = offset;
        a.size = aligned.size;
        a.block = blockIndex;
        a.mapped = b.mapped ? b.mapped + offset : nullptr;
        stats_.allocations++;
        stats_.bytesUsed += aligned.size;
        return a;
    };

    if (aligned.size > blockSize_ / 2) {
        const uint32_t b =
            createBlock(type, alignUp(aligned.size, aligned.alignment), linear, true, name);
        blocks_[b].freeRanges.clear();
        return finish(b, 0);
    }
    for (uint32_t i = 0; i < blocks_.size(); ++i) {
        Block& b = blocks_[i];
        if (!b.memory || b.dedicated || b.memoryType != type || b.linear != linear) continue;
        VkDeviceSize offset;
        if (tryAllocate(b, aligned, offset)) return finish(i, offset);
    }
    const uint32_t b = createBlock(type, blockSize_, linear, false, name);
    VkDeviceSize offset = 0;
    tryAllocate(blocks_[b], aligned, offset);
    return finish(b, offset);
}

void Allocator::free(Allocation& a) {
    if (!a) return;
    Block& b = blocks_.at(a.block);
    stats_.allocations--;
    stats_.bytesUsed -= a.size;
    b.liveAllocations--;
    if (b.dedicated) {
        vkFreeMemory(context_.device(), b.memory, nullptr);
        stats_.blocks--;
        stats_.bytesReserved -= b.size;
        b = Block{};
    } else {
        // Insert the range back in offset order and merge with touching neighbours.
        auto it = std::lower_bound(b.freeRanges.begin(), b.freeRanges.end(), a.offset,
                                   [](const Range& r, VkDeviceSize off) { return r.offset < off; });
        it = b.freeRanges.insert(it, Range{a.offset, a.size});
        if (it + 1 != b.freeRanges.end() && it->offset + it->size == (it + 1)->offset) {
            it->size += (it + 1)->size;
            b.freeRanges.erase(it + 1);
        }
        if (it != b.freeRanges.begin() && (it - 1)->offset + (it - 1)->size == it->offset) {
            (it - 1)->size += it->size;
            b.freeRanges.erase(it);
        }
    }
    a = Allocation{};
}

void Allocator::flush(const Allocation& a) const {
    if (!a || a.coherent || !a.mapped) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = a.memory;
    range.offset = a.offset;
    range.size = VK_WHOLE_SIZE;
    TEXEL_VK(vkFlushMappedMemoryRanges(context_.device(), 1, &range));
}

void Allocator::invalidate(const Allocation& a) const {
    if (!a || a.coherent || !a.mapped) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = a.memory;
    range.offset = a.offset;
    range.size = VK_WHOLE_SIZE;
    TEXEL_VK(vkInvalidateMappedMemoryRanges(context_.device(), 1, &range));
}

MemoryStats Allocator::stats() const {
    return stats_;
}

} // namespace texel
