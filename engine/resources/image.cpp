#include "engine/resources/image.h"

#include "engine/vk/check.h"

#include <algorithm>
#include <utility>

namespace texel {

uint32_t fullMipCount(uint32_t w, uint32_t h, uint32_t d) {
    uint32_t m = std::max({w, h, d}), levels = 1;
    while (m > 1) {
        m /= 2;
        ++levels;
    }
    return levels;
}

uint32_t mipSize(uint32_t size, uint32_t level) {
    return level >= 32 ? 1u : std::max(1u, size >> level);
}

VkExtent3D mipExtent(const ImageDesc& d, uint32_t level) {
    return {mipSize(d.width, level), mipSize(d.height, level),
            d.kind == ImageKind::Image3D ? mipSize(d.depth, level) : 1u};
}

uint32_t layerCount(const ImageDesc& d) {
    return d.kind == ImageKind::Cube ? 6u : d.layers;
}

ImageDesc resolvedDesc(ImageDesc d) {
    d.layers = layerCount(d);
    if (d.kind != ImageKind::Image3D) d.depth = 1;
    if (d.mipLevels == 0) d.mipLevels = fullMipCount(d.width, d.height, d.depth);
    return d;
}

bool isDepthFormat(VkFormat f) {
    return f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D24_UNORM_S8_UINT ||
           f == VK_FORMAT_D16_UNORM || f == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

VkImageAspectFlags aspectOf(VkFormat f) {
    return isDepthFormat(f) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

uint32_t formatSize(VkFormat f) {
    switch (f) {
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8_SRGB:
        return 1;
    case VK_FORMAT_R8G8_UNORM:
        return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
        return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
        return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
        return 16;
    case VK_FORMAT_R16_SFLOAT:
        return 2;
    default:
        throw Error("formatSize: format " + std::to_string(int(f)) + " is not supported");
    }
}

bool isSrgbFormat(VkFormat f) {
    return f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_R8_SRGB;
}

VkFormat storageFormat(VkFormat f) {
    switch (f) {
    case VK_FORMAT_R8G8B8A8_SRGB:
        return VK_FORMAT_R8G8B8A8_UNORM;
    case VK_FORMAT_B8G8R8A8_SRGB:
        return VK_FORMAT_B8G8R8A8_UNORM;
    case VK_FORMAT_R8_SRGB:
        return VK_FORMAT_R8_UNORM;
    default:
        return f;
    }
}

Image::Image(Allocator& allocator, const ImageDesc& descIn, const std::string& name)
    : allocator_(&allocator), desc_(resolvedDesc(descIn)), name_(name) {
    Context& ctx = allocator.context();
    const ImageDesc& d = desc_;
    const uint32_t limit = d.kind == ImageKind::Image3D ? ctx.features().maxImageDimension3D
                           : d.kind == ImageKind::Cube  ? ctx.features().maxImageDimensionCube
                                                        : ctx.features().maxImageDimension2D;
    if (d.width == 0 || d.height == 0 || d.depth == 0)
        throw InputError("image '" + name + "': size " + std::to_string(d.width) + "x" +
                         std::to_string(d.height) + " is empty");
    if (std::max({d.width, d.height, d.depth}) > limit)
        throw InputError("image '" + name + "': " + std::to_string(d.width) + "x" +
                         std::to_string(d.height) + " exceeds the device limit of " +
                         std::to_string(limit));
    // A 2D view may hold only one layer, so a layered 2D image would have no whole view.
    if ((d.kind == ImageKind::Image2D || d.kind == ImageKind::Image3D) && d.layers != 1)
        throw Error("image '" + name + "': " + std::to_string(d.layers) +
                    " layers need ImageKind::Array2D (or Cube)");

    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = d.kind == ImageKind::Image3D ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
    info.format = d.format;
    info.extent = {d.width, d.height, d.depth};
    info.mipLevels = d.mipLevels;
    info.arrayLayers = d.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = d.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (d.kind == ImageKind::Cube) info.flags |= VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    // EXTENDED_USAGE: usages only some view format supports (STORAGE on an sRGB image, written
    // through a UNORM view) are allowed on a mutable-format image.
    if (d.mutableFormat)
        info.flags |= VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT | VK_IMAGE_CREATE_EXTENDED_USAGE_BIT;
    TEXEL_VK(vkCreateImage(ctx.device(), &info, nullptr, &image_));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device(), image_, &req);
    allocation_ = allocator.allocate(req, MemoryUsage::DeviceLocal, false, name);
    TEXEL_VK(vkBindImageMemory(ctx.device(), image_, allocation_.memory, allocation_.offset));
    ctx.setName(VK_OBJECT_TYPE_IMAGE, uint64_t(image_), name);

    // The image's own-format views cannot carry usages that format lacks (e.g. STORAGE on
    // sRGB): restrict them; other-format views (storageView) carry those usages instead.
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), d.format, &props);
    VkImageViewUsageCreateInfo viewUsage{VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO};
    viewUsage.usage = d.usage;
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
        viewUsage.usage &= ~VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT);
    auto makeView = [&](VkImageViewType type, uint32_t baseMip, uint32_t mips, uint32_t baseLayer,
                        uint32_t layers) {
        VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        if (viewUsage.usage != d.usage) v.pNext = &viewUsage;
        v.image = image_;
        v.viewType = type;
        v.format = d.format;
        v.subresourceRange = {aspectOf(d.format), baseMip, mips, baseLayer, layers};
        VkImageView view;
        TEXEL_VK(vkCreateImageView(ctx.device(), &v, nullptr, &view));
        return view;
    };
    // A view in storageFormat() with one usage only (STORAGE or SAMPLED), so it stays valid
    // whatever else the image's usage holds.
    const VkFormat storeFormat = storageFormat(d.format);
    auto makeStoreFormatView = [&](VkImageViewType type, uint32_t mip, uint32_t layers,
                                   VkImageUsageFlags usage, const std::string& what) {
        VkImageViewUsageCreateInfo only{VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO};
        only.usage = usage;
        VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        v.pNext = &only;
        v.image = image_;
        v.viewType = type;
        v.format = storeFormat;
        v.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 1, 0, layers};
        VkImageView view;
        TEXEL_VK(vkCreateImageView(ctx.device(), &v, nullptr, &view));
        ctx.setName(VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(view), name + " " + what);
        return view;
    };
    VkImageViewType wholeType = VK_IMAGE_VIEW_TYPE_2D, levelType = VK_IMAGE_VIEW_TYPE_2D;
    switch (d.kind) {
    case ImageKind::Image2D:
        break;
    case ImageKind::Cube:
        wholeType = VK_IMAGE_VIEW_TYPE_CUBE;
        levelType = VK_IMAGE_VIEW_TYPE_2D_ARRAY; // storage writes address faces as layers
        break;
    case ImageKind::Image3D:
        wholeType = levelType = VK_IMAGE_VIEW_TYPE_3D;
        break;
    case ImageKind::Array2D:
        wholeType = levelType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
        break;
    }
    view_ = makeView(wholeType, 0, d.mipLevels, 0, d.layers);
    ctx.setName(VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(view_), name);
    for (uint32_t m = 0; m < d.mipLevels; ++m)
        mipViews_.push_back(makeView(levelType, m, 1, 0, d.layers));
    // A cube-compatible image may always be viewed as a 2D array of its faces (the background
    // draws the faces themselves: passes/envmap/background_pass.h).
    if (d.kind == ImageKind::Cube) {
        cubeArrayView_ = makeView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, d.mipLevels, 0, d.layers);
        ctx.setName(VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(cubeArrayView_), name + " faces");
    }
    // Rendering into one layer (a shadow-map cascade, a cube face) needs a view of just that
    // layer. Made here, once, so no pass creates a view while recording (STYLE.md point 14).
    constexpr VkImageUsageFlags kAttachment =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (d.layers > 1 && (d.usage & kAttachment))
        for (uint32_t m = 0; m < d.mipLevels; ++m)
            for (uint32_t l = 0; l < d.layers; ++l)
                layerViews_.push_back(makeView(VK_IMAGE_VIEW_TYPE_2D, m, 1, l, 1));

    // Compute passes store through these (mipgen: every level of a 2D, cube or array image as
    // 2D_ARRAY, which its shaders bind). An sRGB image may only have UNORM views if it is
    // mutable-format; a 3D image has no 2D_ARRAY views without 2D_ARRAY_COMPATIBLE.
    const bool otherFormat = storeFormat != d.format;
    VkFormatProperties storeProps;
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), storeFormat, &storeProps);
    if ((d.usage & VK_IMAGE_USAGE_STORAGE_BIT) && d.kind != ImageKind::Image3D &&
        !isDepthFormat(d.format) && (d.mutableFormat || !otherFormat) &&
        (storeProps.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
        for (uint32_t m = 0; m < d.mipLevels; ++m)
            storageViews_.push_back(makeStoreFormatView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, m, d.layers,
                                                        VK_IMAGE_USAGE_STORAGE_BIT,
                                                        "storage mip " + std::to_string(m)));
    // Passes that read an sRGB image's bytes (a summed-area table of the 0..255 codes) sample
    // mip 0, layer 0 through its UNORM twin.
    if (otherFormat && d.mutableFormat && (d.usage & VK_IMAGE_USAGE_SAMPLED_BIT) &&
        d.kind != ImageKind::Image3D)
        storedBytesView_ = makeStoreFormatView(VK_IMAGE_VIEW_TYPE_2D, 0, 1,
                                               VK_IMAGE_USAGE_SAMPLED_BIT, "stored bytes");
}

VkImageView Image::storageView(uint32_t level) const {
    if (level >= storageViews_.size())
        throw Error("image '" + name_ + "': no storage view of mip " + std::to_string(level) +
                    (storageViews_.empty()
                         ? " (storage views need STORAGE usage, a 2D, cube or array image, a "
                           "storable format, and mutableFormat for sRGB)"
                         : " (out of range)"));
    return storageViews_[level];
}

VkImageView Image::arrayView() const {
    if (desc_.kind == ImageKind::Array2D) return view_;
    if (!cubeArrayView_)
        throw Error("image '" + name_ + "': no 2D-array view (made for cube and array images)");
    return cubeArrayView_;
}

VkImageView Image::storedBytesView() const {
    if (!storedBytesView_)
        throw Error("image '" + name_ +
                    "': no stored-bytes view (made for a mutable-format sRGB image with SAMPLED "
                    "usage only)");
    return storedBytesView_;
}

VkImageView Image::layerView(uint32_t level, uint32_t layer) const {
    if (layerViews_.empty() || level >= desc_.mipLevels || layer >= desc_.layers)
        throw Error("image '" + name_ + "': no view of mip " + std::to_string(level) + " layer " +
                    std::to_string(layer) +
                    (layerViews_.empty()
                         ? " (layer views need several layers and an attachment usage)"
                         : " (out of range)"));
    return layerViews_[size_t(level) * desc_.layers + layer];
}

Image::~Image() {
    release();
}

Image::Image(Image&& o) noexcept {
    *this = std::move(o);
}

Image& Image::operator=(Image&& o) noexcept {
    if (this != &o) {
        release();
        allocator_ = std::exchange(o.allocator_, nullptr);
        image_ = std::exchange(o.image_, VK_NULL_HANDLE);
        view_ = std::exchange(o.view_, VK_NULL_HANDLE);
        mipViews_ = std::move(o.mipViews_);
        cubeArrayView_ = std::exchange(o.cubeArrayView_, VK_NULL_HANDLE);
        layerViews_ = std::move(o.layerViews_);
        storageViews_ = std::move(o.storageViews_);
        storedBytesView_ = std::exchange(o.storedBytesView_, VK_NULL_HANDLE);
        allocation_ = std::exchange(o.allocation_, Allocation{});
        desc_ = o.desc_;
        name_ = std::move(o.name_);
    }
    return *this;
}

void Image::release() {
    if (!image_) return;
    VkDevice device = allocator_->context().device();
    for (VkImageView v : mipViews_)
        vkDestroyImageView(device, v, nullptr);
    mipViews_.clear();
    if (cubeArrayView_) vkDestroyImageView(device, cubeArrayView_, nullptr);
    cubeArrayView_ = VK_NULL_HANDLE;
    for (VkImageView v : layerViews_)
        vkDestroyImageView(device, v, nullptr);
    layerViews_.clear();
    for (VkImageView v : storageViews_)
        vkDestroyImageView(device, v, nullptr);
    storageViews_.clear();
    if (storedBytesView_) vkDestroyImageView(device, storedBytesView_, nullptr);
    storedBytesView_ = VK_NULL_HANDLE;
    vkDestroyImageView(device, view_, nullptr);
    vkDestroyImage(device, image_, nullptr);
    allocator_->free(allocation_);
    image_ = VK_NULL_HANDLE;
}

VkExtent3D Image::extent(uint32_t level) const {
    return mipExtent(desc_, level);
}

} // namespace texel
