#include "passes/mipgen/storage_views.h"

#include "engine/vk/check.h"

namespace texel {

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

StorageViews::~StorageViews() {
    for (const Entry& e : views_)
        vkDestroyImageView(device_, e.view, nullptr);
}

VkImageView StorageViews::level(Context& ctx, VkImage image, const ImageDesc& desc,
                                uint32_t level) {
    return make(ctx, image, desc, level, true);
}

VkImageView StorageViews::sampled2D(Context& ctx, VkImage image, const ImageDesc& desc) {
    return make(ctx, image, desc, 0, false);
}

VkImageView StorageViews::make(Context& ctx, VkImage image, const ImageDesc& desc, uint32_t level,
                               bool array) {
    for (const Entry& e : views_)
        if (e.image == image && e.level == level && e.array == array) return e.view;
    VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    v.image = image;
    v.viewType = array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    v.format = storageFormat(desc.format);
    const uint32_t layers = array ? layerCount(desc) : 1;
    v.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, layers};
    // Storage (level views: read and written with imageLoad/imageStore) or sampled (sampled2D:
    // texelFetch of stored bytes) only, so the view stays valid whatever else the image's usage
    // holds.
    VkImageViewUsageCreateInfo usage{VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO};
    usage.usage = array ? VK_IMAGE_USAGE_STORAGE_BIT : VK_IMAGE_USAGE_SAMPLED_BIT;
    v.pNext = &usage;
    VkImageView view;
    TEXEL_VK(vkCreateImageView(ctx.device(), &v, nullptr, &view));
    ctx.setName(VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(view),
                "storage view mip " + std::to_string(level));
    views_.push_back({image, level, array, view});
    return view;
}

} // namespace texel
