#pragma once
// A VkBuffer with its sub-allocated memory. Move-only; destroyed with its owner.
#include "engine/memory/allocator.h"

#include <cstring>
#include <string>

namespace texel {

class Buffer {
  public:
    Buffer() = default;
    Buffer(Allocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
           const std::string& name);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    VkBufferUsageFlags usage() const { return usage_; }
    const std::string& name() const { return name_; }
    // Host pointer for Upload/Readback buffers (null for DeviceLocal).
    std::byte* mapped() const { return allocation_.mapped; }
    void write(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    void flush() const { allocator_->flush(allocation_); }
    void invalidate() const { allocator_->invalidate(allocation_); }
    explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

  private:
    void release();
    Allocator* allocator_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    Allocation allocation_;
    VkDeviceSize size_ = 0;
    VkBufferUsageFlags usage_ = 0;
    std::string name_;
};

} // namespace texel
