#pragma once
// TransientCache: owns the physical images and buffers behind a graph's transient resources,
// so executing a compiled graph again (or a rebuilt graph with the same transients, e.g. one
// per frame) reuses them instead of allocating every time. Entries match by name and
// description; each entry serves at most one resource per execution.
//
// Bounded: the graph calls trim() in every execution, which destroys entries no execution has
// claimed in the last `keepExecutions` (so a viewer resized every frame keeps at most that many
// generations of its transients). Destroying is safe when the GPU has finished executions older
// than that: run() waits for its own, and a caller of execute() may have at most
// keepExecutions - 1 other executions in flight while recording.
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace texel {

class TransientCache {
  public:
    explicit TransientCache(uint32_t keepExecutions = 3)
        : keep_(keepExecutions ? keepExecutions : 1) {}

    // Starts an execution: every entry becomes free to be claimed again.
    void beginFrame() { ++frame_; }
    Image& image(Allocator& allocator, const std::string& name, const ImageDesc& desc);
    Buffer& buffer(Allocator& allocator, const std::string& name, VkDeviceSize size,
                   VkBufferUsageFlags usage, MemoryUsage memory);
    // Destroys entries not claimed by this execution or the keepExecutions - 1 before it.
    void trim();
    size_t imageCount() const { return images_.size(); }
    size_t bufferCount() const { return buffers_.size(); }
    // Images and buffers created so far (a steady-state frame loop leaves it unchanged).
    uint64_t createdCount() const { return created_; }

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
    uint32_t keep_;
    uint64_t created_ = 0;
};

} // namespace texel
