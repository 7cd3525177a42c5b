#include "engine/resources/buffer.h"

#include "engine/vk/check.h"

#include <utility>

namespace texel {

Buffer::Buffer(Allocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage,
               MemoryUsage memory, const std::string& name)
    : allocator_(&allocator), size_(size), usage_(usage), name_(name) {
    if (size == 0) throw Error("buffer '" + name + "': size is 0");
    Context& ctx = allocator.context();
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    TEXEL_VK(vkCreateBuffer(ctx.device(), &info, nullptr, &buffer_));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device(), buffer_, &req);
    allocation_ = allocator.allocate(req, memory, true, name);
    TEXEL_VK(vkBindBufferMemory(ctx.device(), buffer_, allocation_.memory, allocation_.offset));
    ctx.setName(VK_OBJECT_TYPE_BUFFER, uint64_t(buffer_), name);
}

Buffer::~Buffer() {
    release();
}

Buffer::Buffer(Buffer&& o) noexcept {
    *this = std::move(o);
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        release();
        allocator_ = std::exchange(o.allocator_, nullptr);
        buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
        allocation_ = std::exchange(o.allocation_, Allocation{});
        size_ = o.size_;
        usage_ = o.usage_;
        name_ = std::move(o.name_);
    }
    return *this;
}

void Buffer::release() {
    if (!buffer_) return;
    vkDestroyBuffer(allocator_->context().device(), buffer_, nullptr);
    allocator_->free(allocation_);
    buffer_ = VK_NULL_HANDLE;
}

void Buffer::write(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (!mapped()) throw Error("buffer '" + name_ + "' is not host-visible");
    if (offset + bytes > size_) throw Error("buffer '" + name_ + "': write past its end");
    std::memcpy(mapped() + offset, data, bytes);
    flush();
}

} // namespace texel
