#include "tools/texel-view/viewer.h"

#include "engine/render/device_budget.h"
#include "engine/vk/check.h"
#include "tools/common/print_timings.h"
#include "tools/texel-view/frame_record.h"
#include "tools/texel-view/hot_reload.h"
#include "tools/texel-view/panel_frame.h"
#include "tools/texel-view/script_runner.h"
#include "tools/texel-view/viewer_keys.h"
#include "tools/texel-view/viewer_screenshots.h"
#include "tools/texel-view/viewer_session.h"
#include "tools/texel-view/viewer_window.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

namespace texel {
namespace {

// The frame loop: the scene's frames in `window` until it is closed (or options.frames are
// shown). Each frame: events polled; the window's size followed (nothing while minimized) and
// the frame before waited for; then, with no frame in flight, the script's steps, the keys, the
// scene file and shader reloads, the panel; then one graph recorded, submitted and presented.
void showFrames(const ViewerOptions& options, Window& window, Context& ctx) {
    WindowSurface surface(ctx, window.window);
    ViewerSession s(options, ctx, window.window, surface.surface);
    if (!options.vsync) s.setVsync(false);

    ScriptRunner script(options.script);
    s.presenter.setTimed(script.timesFrames());
    auto start = std::chrono::steady_clock::now();
    auto last = start;
    uint32_t frame = 0, framesThisSecond = 0;
    bool submitted = false;
    std::vector<std::filesystem::path> shots; // of the next frame rendered
    bool paused = false;                      // Space; N renders one frame
    uint32_t latencyFrame = 0;                // --latency: the frame that took input
    double latencyInput = 0;                  // ... and when the input came (0: no such frame)
    while (!glfwWindowShouldClose(window.window) &&
           (options.frames == 0 || frame < options.frames)) {
        glfwPollEvents();
        if (!s.presenter.ready(frame, s.input.iconified)) continue;
        // --latency: the frame that took the input is rendered and presented now.
        if (latencyInput > 0) {
            const double done = wallSeconds();
            std::printf("texel-view: latency: input at %.6f, frame %u done at %.6f: %.1f ms "
                        "after the input callback\n",
                        latencyInput, latencyFrame, done, (done - latencyInput) * 1000.0);
            std::fflush(stdout);
            latencyInput = 0;
        }
        const auto now = std::chrono::steady_clock::now();
        if (submitted) { // the frame before: its wall time and its passes' GPU times
            std::vector<PassTiming> passes = s.timer.results();
            for (const PassTiming& p : passes)
                s.presenter.split().gpu += p.ms;
            s.panel.addFrame(std::chrono::duration<double, std::milli>(now - last).count(),
                             std::move(passes));
        }
        submitted = false;
        last = now;

        // Input and live changes, with no frame in flight: the script's steps for this frame,
        // then keys, then the scene file and shaders, then the panel.
        FrameRequests requests;
        requests.keys = std::exchange(s.input.keys, {});
        const double inputAt = std::exchange(s.input.firstEvent, 0.0);
        script.takeSteps(s, frame, requests, shots);
        for (int key : requests.keys) {
            const KeyEffects e =
                handleKey(*s.renderer, s.panel, window.window, key, s.input.orbit.camera());
            if (e.screenshot) shots.push_back(nextScreenshotPath(s.scene()));
            requests.resetCamera = requests.resetCamera || e.resetCamera;
            paused = paused != e.togglePause;
            requests.stepOnce = requests.stepOnce || e.step;
            if (e.toggleVsync) s.setVsync(!s.presenter.vsync());
        }
        const bool waited = script.waitsAt(frame); // for an edit: the watches look at once
        if (reloadSceneFile(s, waited)) requests.cameraChanged = true;
        reloadShaders(s, frame, waited);
        // Paused: nothing is rendered, the last frame stays on screen (and in its screenshot's
        // file), and the script waits.
        if (paused && !requests.stepOnce) {
            glfwWaitEventsTimeout(0.05);
            continue;
        }

        drawPanel(s, script, frame, requests);
        if (s.panel.takeCameraReset() || requests.resetCamera) {
            s.input.orbit = OrbitCamera(s.scene().camera);
        } else if (requests.cameraChanged) {
            s.input.orbit = OrbitCamera(s.renderer->camera());
        }

        const std::optional<uint32_t> image = s.presenter.acquire();
        if (!image) continue; // the steps taken stay taken; the shots wait for the next frame

        const bool lastFrame = options.frames && frame + 1 == options.frames;
        if (lastFrame && !options.screenshot.empty()) shots.push_back(options.screenshot);
        s.renderer->setCamera(s.input.orbit.camera());
        RenderGraph graph;
        const std::unique_ptr<Readback> shot = recordFrame(s, graph, *image, !shots.empty());
        s.presenter.submitAndPresent(*image);
        submitted = true;
        if (options.latency && inputAt > 0) latencyFrame = frame, latencyInput = inputAt;

        if (shot) {
            s.presenter.waitForFrame();
            writeScreenshots(shot->result(), s.presenter.swapchain().format(), shots, frame);
            shots.clear();
        }
        ++frame;
        ++framesThisSecond;
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (seconds >= 1.0) {
            const std::string title = "texel-view — " + s.scene().name + " — " +
                                      std::to_string(int(framesThisSecond / seconds + 0.5)) +
                                      " fps";
            glfwSetWindowTitle(window.window, title.c_str());
            start = std::chrono::steady_clock::now();
            framesThisSecond = 0;
        }
    }
    vkDeviceWaitIdle(ctx.device());
    if (options.timings)
        printTimings(submitted ? s.timer.results() : std::vector<PassTiming>{},
                     "of the last frame shown", "(no timestamp support, or no frame shown)", "");
}

} // namespace

int runViewer(const ViewerOptions& options) {
    GlfwSession glfw;
    ContextOptions ctxOptions;
    ctxOptions.validation = options.validate;
    ctxOptions.deviceName = options.device;
    ctxOptions.swapchain = true;
    ctxOptions.instanceExtensions = glfwInstanceExtensions();

    const Scene& scene = options.scene;
    Window window(scene.output.width, scene.output.height, "texel-view — " + scene.name);
    std::shared_ptr<ValidationLog> validation;
    {
        Context ctx(ctxOptions);
        validation = ctx.sharedValidationLog();
        // What the scene asks of one allocation, before the device works (exit 2 naming the key).
        checkSceneFitsDevice(scene, deviceLimits(ctx));
        showFrames(options, window, ctx);
    } // the device is destroyed here: the layer reports any Vulkan object left alive
    if (options.validate && validation->anyProblems()) {
        std::fprintf(stderr, "texel-view: %s\n", validation->summary().c_str());
        return 1;
    }
    return 0;
}

} // namespace texel
