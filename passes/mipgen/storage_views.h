#pragma once
// StorageViews: per-mip 2D-array views of an image in a format compute shaders can store to
// (the UNORM twin of an sRGB format; lavapipe, like most drivers, cannot store to sRGB).
//
// The graph hands a pass the image's own-format views only, so a pass that reinterprets the
// format makes its views while it executes. They live in a StorageViews owned (shared_ptr) by
// the pass's execute lambda, i.e. by the graph: destroyed with the graph, after its work has been
// waited for — the same lifetime rule as the graph's transients.
#include "engine/resources/image.h"
#include "engine/vk/context.h"

#include <vector>

namespace texel {

// The format a storage view of `format` uses: sRGB -> UNORM with the same layout; others as is.
VkFormat storageFormat(VkFormat format);
bool isSrgbFormat(VkFormat format);

class StorageViews {
  public:
    explicit StorageViews(VkDevice device) : device_(device) {}
    ~StorageViews();
    StorageViews(const StorageViews&) = delete;
    StorageViews& operator=(const StorageViews&) = delete;

    // A 2D_ARRAY view of mip `level`, every layer (cube faces are layers), in storageFormat(),
    // usable as a storage image (the image needs STORAGE usage).
    VkImageView level(Context& ctx, VkImage image, const ImageDesc& desc, uint32_t level);

    // A 2D view of mip 0, layer 0, in storageFormat(), for sampling (texelFetch of stored bytes).
    VkImageView sampled2D(Context& ctx, VkImage image, const ImageDesc& desc);

  private:
    VkImageView make(Context& ctx, VkImage image, const ImageDesc& desc, uint32_t level,
                     bool array);
    struct Entry {
        VkImage image;
        uint32_t level;
        bool array;
        VkImageView view;
    };
    VkDevice device_;
    std::vector<Entry> views_;
};

} // namespace texel
