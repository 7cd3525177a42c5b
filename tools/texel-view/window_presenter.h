#pragma once
// The window's swapchain and its one frame in flight (frame_sync.h): following the window's size,
// waiting while it is minimized and making the swapchain again when it is restored, and each
// frame's acquire, submit and present.
#include "tools/texel-view/frame_split.h"
#include "tools/texel-view/frame_sync.h"
#include "tools/texel-view/swapchain.h"

#include <cstdint>
#include <optional>

struct GLFWwindow;

namespace texel {

class WindowPresenter {
  public:
    WindowPresenter(Context& ctx, GLFWwindow* window, VkSurfaceKHR surface);

    Swapchain& swapchain() { return swapchain_; }
    const Swapchain& swapchain() const { return swapchain_; }
    VkCommandBuffer cmd() const { return sync_.cmd; }

    // After the events are polled, before frame `frame`. False while the window is minimized (a
    // 0x0 framebuffer, or `iconified` by the window manager): it waits for an event and the
    // caller goes round again, rendering nothing. Otherwise the swapchain has the window's size
    // (made again after a resize, a restore or an out-of-date image; the surface may have
    // changed while minimized) and the frame before is done (its fence waited).
    bool ready(uint32_t frame, bool iconified);
    // The next swapchain image, the fence reset for this frame's submit; or nullopt when the
    // swapchain is out of date (made again at the next ready()).
    std::optional<uint32_t> acquire();
    // cmd() submitted (waiting for the image's acquire at colour output, signalling the fence),
    // then the image presented.
    void submitAndPresent(uint32_t image);
    // Waits for the frame submitted last.
    void waitForFrame();

    // vsync on (FIFO) or off (mailbox, else immediate); prints the present mode. No frame may be
    // in flight.
    void setVsync(bool on);
    bool vsync() const { return vsync_; }
    // The frames' wall time by step since the last restart (the script's frametime).
    FrameSplit& split() { return split_; }
    // While timed, each frame's fence is waited before its present (FrameSplit's "rendering").
    void setTimed(bool timed) { timed_ = timed; }

  private:
    Context& ctx_;
    GLFWwindow* window_;
    Swapchain swapchain_;
    FrameSync sync_;
    bool outOfDate_ = false; // an acquire or present said so: made again at the next ready()
    bool minimized_ = false; // waiting for a restore
    bool vsync_ = true;
    bool timed_ = false;
    FrameSplit split_;
};

} // namespace texel
