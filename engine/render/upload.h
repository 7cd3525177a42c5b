#pragma once
// Moving data between the CPU and GPU resources, as render-graph passes (so the graph derives
// every barrier). An Uploader keeps its staging buffers alive until the graph has run.
#include "engine/core/image_data.h"
#include "engine/graph/render_graph.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"

#include <deque>
#include <functional>
#include <string>

namespace texel {

// The Vulkan format that holds an ImageData of this type/channels/colour space.
// 3-channel data has no widely supported format: convert to 4 channels first.
VkFormat vkFormatFor(const ImageData& image);

// Another way to fill an image's mip chain than blits. The engine cannot depend on passes/, so
// the compute generator (passes/mipgen) comes in from above as one of these (FrameRenderer
// supplies it).
struct MipChainRecorder {
    // Whether it takes an image of this description (format, kind, size)...
    std::function<bool(const ImageDesc&)> takes;
    // ...and what the image then needs beyond SAMPLED | TRANSFER (usage, mutableFormat).
    std::function<void(ImageDesc&)> prepare;
    // Records the chain of an image whose level 0 has been written; returns the final handle.
    std::function<ImageHandle(RenderGraph&, ImageHandle, const ImageDesc&, const std::string&)>
        record;
    explicit operator bool() const { return takes && prepare && record; }
};

class Uploader {
  public:
    explicit Uploader(Allocator& allocator) : allocator_(allocator) {}

    // Adds a pass copying `data` into `target` (device-local), left in `finalAccess` after the
    // graph.
    BufferHandle uploadBuffer(RenderGraph& graph, Buffer& target, const void* data,
                              VkDeviceSize bytes, Access finalAccess);

    // Adds a pass copying `level0` into mip 0 (layers, e.g. cube faces, stacked vertically in
    // `level0`: its height is the image height times the layer count), then, when the image has
    // more mips, the chain: by `mips` when given (the image made for it: see
    // MipChainRecorder), else one blit pass per level (linear filter; for sRGB formats the blit
    // filters in linear space). Returns the final handle.
    ImageHandle uploadImage(RenderGraph& graph, Image& target, const ImageData& level0,
                            const MipChainRecorder& mips = {});

  private:
    Buffer& stage(const void* data, VkDeviceSize bytes, const std::string& name);
    Allocator& allocator_;
    std::deque<Buffer> staging_;
};

// Adds a pass copying mip `level` of `image` into a host-visible buffer the Readback owns;
// after the graph has run, `result()` returns it as ImageData (format from the image's).
class Readback {
  public:
    Readback(Allocator& allocator, RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
             const std::string& name, uint32_t level = 0, uint32_t layer = 0);
    ImageData result() const;

  private:
    Buffer buffer_;
    ImageData layout_; // size/type/channels of the result, bytes empty
};

} // namespace texel
