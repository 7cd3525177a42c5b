#include "tools/texel-view/window_presenter.h"

#include "engine/vk/check.h"

#include <GLFW/glfw3.h>

#include <cstdio>

namespace texel {
namespace {

VkExtent2D framebufferExtent(GLFWwindow* window) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    return VkExtent2D{uint32_t(w), uint32_t(h)};
}

} // namespace

WindowPresenter::WindowPresenter(Context& ctx, GLFWwindow* window, VkSurfaceKHR surface)
    : ctx_(ctx), window_(window), swapchain_(ctx, surface, framebufferExtent(window)),
      sync_(ctx, swapchain_.imageCount()) {}

bool WindowPresenter::ready(uint32_t frame, bool iconified) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    // Minimized: a 0x0 framebuffer (Windows), or iconified by the window manager (X11 keeps the
    // size; GLFW follows the ICCCM WM_STATE and calls back). Nothing is rendered or presented
    // until an event restores it; the swapchain is then made again, since the surface may have
    // changed meanwhile.
    if (w == 0 || h == 0 || iconified) {
        if (!minimized_) {
            std::printf("texel-view: frame %u: minimized, waiting\n", frame);
            std::fflush(stdout);
            minimized_ = true;
        }
        glfwWaitEvents();
        return false;
    }
    if (minimized_) {
        std::printf("texel-view: frame %u: restored (%dx%d)\n", frame, w, h);
        std::fflush(stdout);
        minimized_ = false;
        outOfDate_ = true;
    }
    if (outOfDate_ || uint32_t(w) != swapchain_.extent().width ||
        uint32_t(h) != swapchain_.extent().height) {
        swapchain_.recreate(VkExtent2D{uint32_t(w), uint32_t(h)});
        sync_.resize(swapchain_.imageCount());
        outOfDate_ = false;
    }
    split_.mark = FrameSplit::Clock::now();
    waitForFrame();
    split_.lap(split_.fence);
    ++split_.frames;
    return true;
}

std::optional<uint32_t> WindowPresenter::acquire() {
    split_.lap(split_.prepare);
    uint32_t index = 0;
    const VkResult acquired = vkAcquireNextImageKHR(ctx_.device(), swapchain_.handle(), UINT64_MAX,
                                                    sync_.acquired, VK_NULL_HANDLE, &index);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        outOfDate_ = true;
        return std::nullopt;
    }
    TEXEL_VK(acquired);
    split_.lap(split_.acquire);
    TEXEL_VK(vkResetFences(ctx_.device(), 1, &sync_.fence));
    return index;
}

void WindowPresenter::submitAndPresent(uint32_t image) {
    split_.lap(split_.record);
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = sync_.acquired;
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = sync_.rendered[image];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = sync_.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    TEXEL_VK(vkQueueSubmit2(ctx_.queue(), 1, &submit, sync_.fence));
    split_.lap(split_.submit);
    if (timed_) {
        waitForFrame();
        split_.lap(split_.rendering);
    }

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &sync_.rendered[image];
    VkSwapchainKHR swapchain = swapchain_.handle();
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain;
    present.pImageIndices = &image;
    const VkResult presented = vkQueuePresentKHR(ctx_.queue(), &present);
    split_.lap(split_.present);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
        outOfDate_ = true;
    else
        TEXEL_VK(presented);
}

void WindowPresenter::waitForFrame() {
    TEXEL_VK(vkWaitForFences(ctx_.device(), 1, &sync_.fence, VK_TRUE, UINT64_MAX));
}

void WindowPresenter::setVsync(bool on) {
    vsync_ = on;
    swapchain_.setVsync(on);
    sync_.resize(swapchain_.imageCount());
    std::printf("texel-view: vsync %s (present mode %s)\n", on ? "on" : "off",
                swapchain_.presentModeName());
    std::fflush(stdout);
}

} // namespace texel
