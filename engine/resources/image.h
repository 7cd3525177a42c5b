#pragma once
// A VkImage with its memory and views: one view of the whole image (2D, cube, 3D or array,
// all mips) and one view per mip level (so a compute pass can read level i and write i+1).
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
VkImageAspectFlags aspectOf(VkFormat format);
bool isDepthFormat(VkFormat format);
// Bytes per texel of the uncompressed formats texel uses; throws Error for others.
uint32_t formatSize(VkFormat format);

class Image {
  public:
    Image() = default;
    Image(Allocator& allocator, const ImageDesc& desc, const std::string& name);
    ~Image();
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkImageView mipView(uint32_t level) const { return mipViews_.at(level); }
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
    Allocation allocation_;
    ImageDesc desc_;
    std::string name_;
};

} // namespace texel
