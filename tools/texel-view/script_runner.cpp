#include "tools/texel-view/script_runner.h"

#include "engine/core/error.h"
#include "tools/texel-view/shadow_layers.h"
#include "tools/texel-view/viewer_keys.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>

#include <sys/resource.h>

namespace texel {
namespace {

// User and system CPU time of the whole process (all threads), seconds.
double processCpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return double(t.tv_sec) + t.tv_usec * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

} // namespace

ScriptRunner::ScriptRunner(const std::vector<ScriptStep>& steps)
    : steps_(steps), cpuAt_(processCpuSeconds()) {}

bool ScriptRunner::waitsAt(uint32_t frame) const {
    return std::any_of(steps_.begin(), steps_.end(), [&](const ScriptStep& s) {
        return s.action == ScriptAction::Wait && s.frame == frame;
    });
}

bool ScriptRunner::timesFrames() const {
    return std::any_of(steps_.begin(), steps_.end(),
                       [](const ScriptStep& s) { return s.action == ScriptAction::FrameTime; });
}

void ScriptRunner::pressClick(uint32_t frame) {
    if (!click_) return;
    ImGuiIO& io = ImGui::GetIO();
    const bool moves = click_->dx != 0 || click_->dy != 0;
    const uint32_t held = moves ? 2 : 1; // frames the button is down
    // ImGui reads a held widget's motion as this frame's position less the last frame's.
    const bool moved = moves && frame > clickFrame_;
    io.MousePos =
        ImVec2(click_->x + (moved ? click_->dx : 0.0f), click_->y + (moved ? click_->dy : 0.0f));
    io.MouseDown[0] = frame < clickFrame_ + held;
    if (frame >= clickFrame_ + held) click_.reset();
}

void ScriptRunner::takeSteps(ViewerSession& s, uint32_t frame, FrameRequests& requests,
                             std::vector<std::filesystem::path>& shots) {
    for (; next_ < steps_.size() && steps_[next_].frame <= frame; ++next_) {
        const ScriptStep& step = steps_[next_];
        switch (step.action) {
        case ScriptAction::Changes: {
            ChangeResult r;
            try {
                r = s.renderer->apply(step.changes);
            } catch (const InputError& e) {
                throw InputError(step.where + ": " + e.what());
            }
            printChange("frame " + std::to_string(frame) + " " + joined(step.changes), r);
            requests.cameraChanged = requests.cameraChanged || r.plan.camera;
            break;
        }
        case ScriptAction::Key:
            requests.keys.push_back(step.key);
            break;
        case ScriptAction::Click:
            click_ = Click{float(step.x), float(step.y), float(step.dx), float(step.dy)};
            clickFrame_ = frame;
            break;
        case ScriptAction::Drag: { // as the mouse's left-drag (viewer_input.cpp), in window pixels
            int width = 0, height = 0;
            glfwGetWindowSize(s.window, &width, &height);
            s.input.orbit.drag(step.x, step.y, width);
            break;
        }
        case ScriptAction::Screenshot:
            shots.push_back(step.file);
            break;
        case ScriptAction::Resize:
            glfwSetWindowSize(s.window, int(step.x), int(step.y));
            break;
        case ScriptAction::Minimize:
            // A request to the window manager: its answer (WM_STATE) is awaited here for up to
            // 2 s, so the loop waits from the next frame on. Without a window manager nothing
            // happens.
            glfwIconifyWindow(s.window);
            for (int i = 0; i < 40 && !s.input.iconified; ++i)
                glfwWaitEventsTimeout(0.05);
            break;
        case ScriptAction::Memory:
            std::printf("texel-view: frame %u: resident %llu kB\n", frame,
                        (unsigned long long)residentKilobytes());
            std::fflush(stdout);
            break;
        case ScriptAction::FrameTime: {
            // And the process's CPU time (every thread: llvmpipe's rasterizers too) per frame
            // since the last such step: the work a frame takes, which a loaded machine stretches
            // much less than the wall time.
            const double cpu = processCpuSeconds();
            std::printf("texel-view: frame %u: mean frame time of the last %u: %.3f ms "
                        "(CPU %.3f ms a frame over frames %u-%u)\n",
                        frame, uint32_t(step.x), s.panel.meanFrameMs(size_t(step.x)),
                        frame > cpuFrame_ ? (cpu - cpuAt_) * 1000.0 / (frame - cpuFrame_) : 0.0,
                        cpuFrame_, frame ? frame - 1 : 0);
            s.presenter.split().print();
            s.presenter.split().restart();
            std::fflush(stdout);
            cpuAt_ = cpu, cpuFrame_ = frame;
            break;
        }
        case ScriptAction::View:
            try {
                DebugViewPass::checkSource(step.view, s.renderer->gpuScene(),
                                           shadowLayerCount(s.scene()));
            } catch (const InputError& e) {
                throw InputError(step.where + ": " + e.what());
            }
            s.panel.debug = step.view;
            std::printf("texel-view: frame %u: view %s%s\n", frame, describe(step.view).c_str(),
                        step.view.view == DebugView::Shadow
                            ? shadowLayerText(s.renderer->gpuScene(), step.view.layer).c_str()
                            : "");
            std::fflush(stdout);
            break;
        case ScriptAction::Wait: {
            const auto until = std::chrono::steady_clock::now() +
                               std::chrono::duration<double, std::milli>(step.x);
            if (step.file.empty()) {
                std::this_thread::sleep_until(until);
                break;
            }
            std::error_code ec;
            while (!std::filesystem::exists(step.file, ec) &&
                   std::chrono::steady_clock::now() < until)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            if (!std::filesystem::exists(step.file, ec)) {
                std::printf("texel-view: frame %u: wait: %s not there after %g ms\n", frame,
                            step.file.string().c_str(), step.x);
                std::fflush(stdout);
            }
            break;
        }
        }
    }
}

} // namespace texel
