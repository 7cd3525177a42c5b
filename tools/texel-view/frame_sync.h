#pragma once
// The viewer's one frame in flight: its command buffer, the fence its submit signals, the
// semaphore an acquire signals, and one "rendered" semaphore per swapchain image (a present
// waits on it; reused only after that image's present, so there is one per image).
#include "engine/vk/context.h"

#include <vector>

namespace texel {

struct FrameSync {
    Context& ctx;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE; // made signalled: the first frame does not wait
    VkSemaphore acquired = VK_NULL_HANDLE;
    std::vector<VkSemaphore> rendered; // one per swapchain image

    FrameSync(Context& c, size_t images);
    ~FrameSync(); // waits for the device first
    FrameSync(const FrameSync&) = delete;
    FrameSync& operator=(const FrameSync&) = delete;

    // The semaphores made again for a swapchain of `images` images. No frame may be in flight.
    void resize(size_t images);

  private:
    VkSemaphore makeSemaphore();
    void destroySemaphores();
};

} // namespace texel
