#pragma once
// TransientCache: owns the physical images and buffers behind a graph's transient resources,
// so executing a compiled graph again (or a rebuilt graph with the same transients, e.g. one
// per frame) reuses them instead of allocating every time. Entries match by name and
// description; each entry serves at most one resource per execution.
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace texel {

class TransientCache {
  public:
    // Starts an execution: every entry becomes free to be claimed again.
    void beginFrame() { ++frame_; }
    Image& image(Allocator& allocator, const std::string& name, const ImageDesc& desc);
    Buffer& buffer(Allocator& allocator, const std::string& name, VkDeviceSize size,
                   VkBufferUsageFlags usage, MemoryUsage memory);
    // Destroys entries not claimed since the last beginFrame().
    void trim();
    size_t imageCount() const { return images_.size(); }
    size_t bufferCount() const { return buffers_.size(); }

  private:
    struct ImageEntry {
        std::string name;
        ImageDesc desc;
        std::unique_ptr<Image> image;
        uint64_t frame;
    };
    struct BufferEntry {
        std::string name;
        VkDeviceSize size;
        VkBufferUsageFlags usage;
        MemoryUsage memory;
        std::unique_ptr<Buffer> buffer;
        uint64_t frame;
    };
    std::vector<ImageEntry> images_;
    std::vector<BufferEntry> buffers_;
    uint64_t frame_ = 1;
};

} // namespace texel
