#pragma once
// What a render-graph resource is: its description, where an imported one comes from, the state
// it is in when the graph starts, and which part of it (mips, layers) a pass touches.
#include "engine/graph/access.h"
#include "engine/resources/image.h"

#include <vector>

namespace texel {

class Buffer;

// A range of mip levels and array layers. ALL = "to the end of the image".
struct Subresource {
    static constexpr uint32_t ALL = UINT32_MAX;
    uint32_t baseMip = 0, mipCount = ALL;
    uint32_t baseLayer = 0, layerCount = ALL;

    static Subresource mip(uint32_t level) { return {level, 1, 0, ALL}; }
    static Subresource mips(uint32_t base, uint32_t count) { return {base, count, 0, ALL}; }
    // All mips of one layer (e.g. sampling one shadow cascade).
    static Subresource layer(uint32_t layer) { return {0, ALL, layer, 1}; }
    friend bool operator==(const Subresource&, const Subresource&) = default;
};

// The synchronization state an imported resource is in when the graph begins. The default
// (UNDEFINED, no prior work) means "contents may be discarded".
struct ImageState {
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;

    // The state a previous graph left the image in with exportImage(h, access).
    static ImageState after(Access a) {
        const AccessInfo& i = accessInfo(a);
        return {i.stage, i.access, i.layout};
    }
};

// An image owned outside the graph (a texture, a swapchain image), with the views the Image
// made (external(Image) copies them all). mipViews may be empty when no pass asks for
// per-level views, layerViews when no pass renders into a single layer, storageViews and
// storedBytesView when no pass stores to it or reads its bytes; asking for a missing one in
// execute is an Error naming the pass and the image.
struct ExternalImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    std::vector<VkImageView> mipViews;
    // Every mip and layer as a 2D_ARRAY, for a cube or array (Image::arrayView).
    VkImageView arrayView = VK_NULL_HANDLE;
    // 2D views of one layer of one mip, [mip * layers + layer] (Image::layerView).
    std::vector<VkImageView> layerViews;
    // Per-mip 2D_ARRAY storage views in storageFormat() (Image::storageView).
    std::vector<VkImageView> storageViews;
    // Mip 0, layer 0 sampled in storageFormat(): an sRGB image's bytes (Image::storedBytesView).
    VkImageView storedBytesView = VK_NULL_HANDLE;
    ImageDesc desc; // mipLevels and layers must be the real counts (not 0)
};

ExternalImage external(const Image& image);

// A transient buffer: its usage flags are OR-ed with what its declared accesses need.
struct BufferDesc {
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0;
    MemoryUsage memory = MemoryUsage::DeviceLocal;
};

} // namespace texel
