#include "engine/graph/transient_cache.h"

namespace texel {
namespace {

bool sameDesc(const ImageDesc& a, const ImageDesc& b) {
    return a.kind == b.kind && a.format == b.format && a.width == b.width && a.height == b.height &&
           a.depth == b.depth && a.mipLevels == b.mipLevels && a.layers == b.layers &&
           a.usage == b.usage && a.mutableFormat == b.mutableFormat;
}

} // namespace

Image& TransientCache::image(Allocator& allocator, const std::string& name, const ImageDesc& desc) {
    for (ImageEntry& e : images_) {
        if (e.frame != frame_ && e.name == name && sameDesc(e.desc, desc)) {
            e.frame = frame_;
            return *e.image;
        }
    }
    images_.push_back({name, desc, std::make_unique<Image>(allocator, desc, name), frame_});
    ++created_;
    return *images_.back().image;
}

Buffer& TransientCache::buffer(Allocator& allocator, const std::string& name, VkDeviceSize size,
                               VkBufferUsageFlags usage, MemoryUsage memory) {
    for (BufferEntry& e : buffers_) {
        if (e.frame != frame_ && e.name == name && e.size == size && e.usage == usage &&
            e.memory == memory) {
            e.frame = frame_;
            return *e.buffer;
        }
    }
    buffers_.push_back({name, size, usage, memory,
                        std::make_unique<Buffer>(allocator, size, usage, memory, name), frame_});
    ++created_;
    return *buffers_.back().buffer;
}

void TransientCache::trim() {
    auto stale = [&](uint64_t claimed) { return frame_ - claimed >= keep_; };
    std::erase_if(images_, [&](const ImageEntry& e) { return stale(e.frame); });
    std::erase_if(buffers_, [&](const BufferEntry& e) { return stale(e.frame); });
}

} // namespace texel
