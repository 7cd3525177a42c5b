#pragma once
// A VkImage with its memory and views: one view of the whole image (2D, cube, 3D or array,
// all mips), one view per mip level (so a compute pass can read level i and write i+1), a cube's
// faces as a 2D array (every mip), and,
// for a renderable array or cube, one 2D view per (mip, layer) to render into a single layer.
// A storage image also has per-mip storage views in storageFormat() (an sRGB one is written
// through its UNORM twin), and a mutable-format sRGB image a view that samples its stored bytes.
// Every view is made in the constructor, so no pass creates one while recording (STYLE.md 14).
#include "engine/memory/allocator.h"

#include <string>
#include <vector>

namespace texel {

enum class ImageKind { Image2D, Cube, Image3D, Array2D };

struct ImageDesc {
    ImageKind kind = ImageKind::Image2D;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    uint32_t width = 1, height = 1, depth = 1;
    uint32_t mipLevels = 1; // 0 = full chain down to 1x1
    uint32_t layers = 1;    // 6 for Cube (set automatically), N for Array2D
    VkImageUsageFlags usage = 0;
    // Formats whose views may differ (e.g. an sRGB image written through a UNORM storage view).
    bool mutableFormat = false;
};

uint32_t fullMipCount(uint32_t width, uint32_t height, uint32_t depth = 1);
// The one place a level's size is computed: max(1, size >> level) per axis (Vulkan spec,
// "Image mip level sizing"). depth is 1 for everything but Image3D.
uint32_t mipSize(uint32_t size, uint32_t level);
VkExtent3D mipExtent(const ImageDesc& desc, uint32_t level);
inline VkExtent2D mipExtent2D(const ImageDesc& desc, uint32_t level) {
    const VkExtent3D e = mipExtent(desc, level);
    return {e.width, e.height};
}
// Array layers: always 6 for a cube (whatever desc.layers says), desc.layers otherwise.
uint32_t layerCount(const ImageDesc& desc);
// desc with what creation derives filled in: cube layers, depth 1 unless 3D, the full chain
// for mipLevels = 0. Image and the render graph both describe images this way.
ImageDesc resolvedDesc(ImageDesc desc);
VkImageAspectFlags aspectOf(VkFormat format);
bool isDepthFormat(VkFormat format);
// Bytes per texel of the uncompressed formats texel uses; throws Error for others.
uint32_t formatSize(VkFormat format);
bool isSrgbFormat(VkFormat format);
// The format a storage view of `format` uses: sRGB -> the UNORM format with the same layout
// (lavapipe, like most drivers, cannot store to sRGB); others as they are.
VkFormat storageFormat(VkFormat format);

class Image {
  public:
    Image() = default;
    Image(Allocator& allocator, const ImageDesc& desc, const std::string& name);
    ~Image();
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    // One mip level, every layer: 2D for a 2D image, 2D_ARRAY for a cube or array, 3D for 3D.
    VkImageView mipView(uint32_t level) const { return mipViews_.at(level); }
    // Every mip and layer as a 2D_ARRAY: a cube's six faces as layers (the cube's own view() is
    // a CUBE view), an array's view() itself. Made for cube and array images; Error otherwise.
    VkImageView arrayView() const;
    // A 2D view of one layer (cube face) of one mip, for rendering into it. Made with the image
    // when it has several layers and an attachment usage; Error otherwise.
    VkImageView layerView(uint32_t level, uint32_t layer) const;
    bool hasLayerViews() const { return !layerViews_.empty(); }
    // A 2D_ARRAY view of one mip, every layer (cube faces are layers), in storageFormat(), with
    // STORAGE usage only: what compute shaders imageLoad/imageStore. Made with the image when it
    // has STORAGE usage, is not 3D, storageFormat() supports storage images, and (for a format
    // with a different storage format, i.e. sRGB) mutableFormat is set; Error otherwise.
    VkImageView storageView(uint32_t level) const;
    bool hasStorageViews() const { return !storageViews_.empty(); }
    // A 2D view of mip 0, layer 0, in storageFormat(), with SAMPLED usage only: texelFetch gives
    // the stored bytes, not decoded sRGB. Made for a mutable-format sRGB 2D or array image with
    // SAMPLED usage (other formats' own views already sample their bytes); Error otherwise.
    VkImageView storedBytesView() const;
    bool hasStoredBytesView() const { return storedBytesView_ != VK_NULL_HANDLE; }
    const ImageDesc& desc() const { return desc_; }
    VkImageAspectFlags aspect() const { return aspectOf(desc_.format); }
    VkExtent3D extent(uint32_t level = 0) const;
    const std::string& name() const { return name_; }
    explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

  private:
    void release();
    Allocator* allocator_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    std::vector<VkImageView> mipViews_;
    VkImageView cubeArrayView_ = VK_NULL_HANDLE; // a cube's faces as a 2D array (arrayView)
    std::vector<VkImageView> layerViews_;        // [level * layers + layer]
    std::vector<VkImageView> storageViews_;      // [level], in storageFormat()
    VkImageView storedBytesView_ = VK_NULL_HANDLE;
    Allocation allocation_;
    ImageDesc desc_;
    std::string name_;
};

} // namespace texel
