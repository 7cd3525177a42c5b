#pragma once
// A window's swapchain: images as ExternalImages the render graph can import, recreated on
// resize. Prefers an sRGB format so the tonemap pass's output is encoded on store.
#include "engine/graph/resource_desc.h"
#include "engine/vk/context.h"

#include <vector>

namespace texel {

class Swapchain {
  public:
    Swapchain(Context& ctx, VkSurfaceKHR surface, VkExtent2D wanted);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    void recreate(VkExtent2D wanted);
    // vsync on (FIFO, the default) or off (MAILBOX, else IMMEDIATE, where the surface offers
    // them); recreates the swapchain. No frame may be in flight.
    void setVsync(bool vsync);
    const char* presentModeName() const; // "fifo", "mailbox", "immediate"
    VkSwapchainKHR handle() const { return swapchain_; }
    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    size_t imageCount() const { return images_.size(); }
    const ExternalImage& image(uint32_t index) const { return images_[index]; }

  private:
    void create(VkExtent2D wanted, VkSwapchainKHR old);
    void destroyViews();
    VkPresentModeKHR pickPresentMode(bool vsync) const;

    Context& ctx_;
    VkSurfaceKHR surface_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    VkExtent2D extent_{};
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    std::vector<ExternalImage> images_;
};

} // namespace texel
