#pragma once
// Where a window frame's wall time goes, summed over the frames since the script's last
// `frametime` step, which prints the means (issue 24: a window frame against the GPU's
// timestamps). WindowPresenter takes the laps: the fence wait for the frame before, input and
// panel (up to the acquire), the acquire, the graph and its recording (up to the submit), the
// submit and the present. On lavapipe the present waits for the frame's rendering before copying
// the image to the X server (its software WSI), so while a script times frames (`timed`) the
// presenter waits for the frame's fence first ("rendering"): on the software WSI that moves the
// wait out of the present without changing what the frame does, and "present" is the copy alone.
// `gpu` sums the frame's own timestamps (the render graph's passes), the window's GPU time.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace texel {

struct FrameSplit {
    using Clock = std::chrono::steady_clock;
    uint32_t frames = 0;
    Clock::time_point mark = Clock::now();
    double fence = 0, prepare = 0, acquire = 0, record = 0, submit = 0, rendering = 0, present = 0;
    double gpu = 0;

    // Adds the time since the last mark to `part` and marks now.
    void lap(double& part) {
        const Clock::time_point now = Clock::now();
        part += std::chrono::duration<double, std::milli>(now - mark).count();
        mark = now;
    }
    void print() const {
        const double n = frames ? double(frames) : 1.0;
        std::printf("texel-view:   a frame: fence wait %.3f, input and panel %.3f, acquire %.3f, "
                    "graph and recording %.3f, submit %.3f, rendering %.3f, present %.3f ms; "
                    "its timestamps %.3f ms\n",
                    fence / n, prepare / n, acquire / n, record / n, submit / n, rendering / n,
                    present / n, gpu / n);
    }
    // From now on, this frame counted (a frametime step runs inside a frame).
    void restart() { *this = FrameSplit{1, mark}; }
};

} // namespace texel
