#include "tools/texel-view/swapchain.h"

#include "engine/vk/check.h"

#include <algorithm>

namespace texel {

Swapchain::Swapchain(Context& ctx, VkSurfaceKHR surface, VkExtent2D wanted)
    : ctx_(ctx), surface_(surface) {
    VkBool32 supported = VK_FALSE;
    TEXEL_VK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice(), ctx.queueFamily(), surface,
                                                  &supported));
    if (!supported) throw Error(ctx.deviceName() + ": its queue cannot present to this window");

    uint32_t count = 0;
    TEXEL_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    TEXEL_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, &count,
                                                  formats.data()));
    if (formats.empty()) throw Error("the window surface offers no formats");
    auto srgb = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
        return (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
               f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    });
    if (srgb == formats.end())
        throw Error("the window surface has no 8-bit sRGB format (texel's display output is sRGB)");
    format_ = srgb->format;
    colorSpace_ = srgb->colorSpace;
    create(wanted, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
    destroyViews();
    if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
}

void Swapchain::destroyViews() {
    for (ExternalImage& i : images_)
        vkDestroyImageView(ctx_.device(), i.view, nullptr);
    images_.clear();
}

void Swapchain::recreate(VkExtent2D wanted) {
    vkDeviceWaitIdle(ctx_.device());
    destroyViews();
    VkSwapchainKHR old = swapchain_;
    create(wanted, old);
    vkDestroySwapchainKHR(ctx_.device(), old, nullptr);
}

// vsync on: FIFO (always offered). Off: MAILBOX (no tearing) if offered, else IMMEDIATE, else
// FIFO after all.
VkPresentModeKHR Swapchain::pickPresentMode(bool vsync) const {
    if (vsync) return VK_PRESENT_MODE_FIFO_KHR;
    uint32_t count = 0;
    TEXEL_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physicalDevice(), surface_, &count,
                                                       nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    TEXEL_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physicalDevice(), surface_, &count,
                                                       modes.data()));
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
        if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
    return VK_PRESENT_MODE_FIFO_KHR;
}

void Swapchain::setVsync(bool vsync) {
    presentMode_ = pickPresentMode(vsync);
    recreate(extent_);
}

const char* Swapchain::presentModeName() const {
    switch (presentMode_) {
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    default: return "fifo";
    }
}

void Swapchain::create(VkExtent2D wanted, VkSwapchainKHR old) {
    VkSurfaceCapabilitiesKHR caps;
    TEXEL_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice(), surface_, &caps));
    extent_ = caps.currentExtent.width != UINT32_MAX
                  ? caps.currentExtent
                  : VkExtent2D{std::clamp(wanted.width, caps.minImageExtent.width,
                                          caps.maxImageExtent.width),
                               std::clamp(wanted.height, caps.minImageExtent.height,
                                          caps.maxImageExtent.height)};
    uint32_t count = std::max(caps.minImageCount, 2u);
    if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = count;
    info.imageFormat = format_;
    info.imageColorSpace = colorSpace_;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    // Transfer source too where offered, so --screenshot can read the presented image back.
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    TEXEL_VK(vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &swapchain_));

    uint32_t n = 0;
    TEXEL_VK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, nullptr));
    std::vector<VkImage> images(n);
    TEXEL_VK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, images.data()));
    for (uint32_t i = 0; i < n; ++i) {
        VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        v.image = images[i];
        v.viewType = VK_IMAGE_VIEW_TYPE_2D;
        v.format = format_;
        v.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view;
        TEXEL_VK(vkCreateImageView(ctx_.device(), &v, nullptr, &view));
        ExternalImage e;
        e.image = images[i];
        e.view = view;
        e.mipViews = {view};
        e.desc =
            ImageDesc{ImageKind::Image2D, format_, extent_.width, extent_.height, 1, 1, 1, usage};
        images_.push_back(e);
    }
}

} // namespace texel
