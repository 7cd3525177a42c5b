#include "tools/texel-view/viewer.h"

#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "engine/render/pipeline_count.h"
#include "engine/render/device_budget.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "engine/vk/check.h"
#include "passes/frame/frame_renderer.h"
#include "passes/shadow/shadow_pass.h"
#include "passes/technique.h"
#include "tools/texel-view/debug_view_pass.h"
#include "tools/texel-view/orbit_camera.h"
#include "tools/texel-view/overlay_pass.h"
#include "tools/texel-view/scene_file_watch.h"
#include "tools/texel-view/shader_reload.h"
#include "tools/texel-view/swapchain.h"
#include "tools/texel-view/viewer_keys.h"
#include "tools/texel-view/viewer_panel.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>
#include <cstdio>
#include <memory>
#include <utility>

#include <sys/resource.h>

namespace texel {
namespace {

// GLFW's own words for its last error (set by the error callback), for our messages.
std::string& lastGlfwError() {
    static std::string text;
    return text;
}
std::string glfwError() {
    const std::string& t = lastGlfwError();
    return t.empty() ? "no reason given (is DISPLAY set? try xvfb-run)"
                     : t + " (is DISPLAY set? try xvfb-run)";
}

// Now on the system clock, in seconds: comparable with another process's (a latency bench that
// stamps the X events it sends).
double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

struct Input {
    OrbitCamera orbit;
    bool dragging = false;
    double lastX = 0, lastY = 0; // the cursor, as its callback last saw it
    std::vector<int> keys;       // keys pressed since the last frame
    double firstEvent = 0;       // wallSeconds() of the first input since the last frame, or 0
    bool iconified = false;      // minimized by the window manager (GLFW's iconify callback)
    void stamp() {
        if (firstEvent == 0) firstEvent = wallSeconds();
    }
};

// Our callbacks are installed before ImGui's GLFW backend, which chains to them; what the panel
// takes (a click on it, typing into it) does not also orbit or trigger a key.
void installCallbacks(GLFWwindow* window, Input* input) {
    glfwSetWindowUserPointer(window, input);
    glfwGetCursorPos(window, &input->lastX, &input->lastY);
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        // The drag starts where the cursor callback last put the cursor: reading
        // glfwGetCursorPos here would give the position after motion that arrived in the same
        // poll, and a fast drag would be lost.
        if (button == GLFW_MOUSE_BUTTON_LEFT)
            in->dragging = action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse;
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        if (in->dragging) {
            in->orbit.drag(x - in->lastX, y - in->lastY);
            in->stamp();
        }
        in->lastX = x, in->lastY = y;
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        if (ImGui::GetIO().WantCaptureMouse) return;
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        in->orbit.zoom(dy);
        in->stamp();
    });
    glfwSetWindowIconifyCallback(window, [](GLFWwindow* w, int iconified) {
        static_cast<Input*>(glfwGetWindowUserPointer(w))->iconified = iconified == GLFW_TRUE;
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        in->keys.push_back(key);
        in->stamp();
    });
}

// ImGui's context and its GLFW backend (input, display size, time), for one window.
struct ImGuiSession {
    explicit ImGuiSession(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini: every run starts with one layout
        ImGui::StyleColorsDark();
        if (!ImGui_ImplGlfw_InitForVulkan(window, true))
            throw Error("ImGui's GLFW backend could not start");
    }
    ~ImGuiSession() {
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
};

// GLFW's lifetime, window and surface, released in the right order.
struct Window {
    GLFWwindow* window = nullptr;
    Window(uint32_t w, uint32_t h, const std::string& title) {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window = glfwCreateWindow(int(w), int(h), title.c_str(), nullptr, nullptr);
        if (!window) throw Error("could not open a window: " + glfwError());
    }
    ~Window() { glfwDestroyWindow(window); }
};

// Where a frame's wall time goes, summed over the frames since the script's last `frametime`
// step, which prints the means (issue 24: a window frame against the GPU's timestamps). On
// lavapipe the present waits for the frame's rendering before copying the image to the X server
// (its software WSI), so "present" holds the GPU's work too.
struct FrameSplit {
    using Clock = std::chrono::steady_clock;
    uint32_t frames = 0;
    Clock::time_point mark;
    double fence = 0, prepare = 0, acquire = 0, record = 0, submit = 0, present = 0;
    // Adds the time since the last mark to `part` and marks now.
    void lap(double& part) {
        const Clock::time_point now = Clock::now();
        part += std::chrono::duration<double, std::milli>(now - mark).count();
        mark = now;
    }
    void print() const {
        const double n = frames ? double(frames) : 1.0;
        std::printf("texel-view:   a frame: fence wait %.3f, input and panel %.3f, acquire %.3f, "
                    "graph and recording %.3f, submit %.3f, present %.3f ms\n",
                    fence / n, prepare / n, acquire / n, record / n, submit / n, present / n);
    }
};

struct FrameSync {
    Context& ctx;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;
    std::vector<VkSemaphore> rendered; // one per swapchain image: reused only after its present

    FrameSync(Context& c, size_t images) : ctx(c) {
        VkCommandPoolCreateInfo p{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        p.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        p.queueFamilyIndex = c.queueFamily();
        TEXEL_VK(vkCreateCommandPool(c.device(), &p, nullptr, &pool));
        VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        a.commandPool = pool;
        a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        a.commandBufferCount = 1;
        TEXEL_VK(vkAllocateCommandBuffers(c.device(), &a, &cmd));
        VkFenceCreateInfo f{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        f.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        TEXEL_VK(vkCreateFence(c.device(), &f, nullptr, &fence));
        resize(images);
    }
    VkSemaphore makeSemaphore() {
        VkSemaphoreCreateInfo s{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore sem;
        TEXEL_VK(vkCreateSemaphore(ctx.device(), &s, nullptr, &sem));
        return sem;
    }
    void resize(size_t images) {
        destroySemaphores();
        acquired = makeSemaphore();
        for (size_t i = 0; i < images; ++i)
            rendered.push_back(makeSemaphore());
    }
    void destroySemaphores() {
        if (acquired) vkDestroySemaphore(ctx.device(), acquired, nullptr);
        for (VkSemaphore s : rendered)
            vkDestroySemaphore(ctx.device(), s, nullptr);
        rendered.clear();
        acquired = VK_NULL_HANDLE;
    }
    ~FrameSync() {
        vkDeviceWaitIdle(ctx.device());
        destroySemaphores();
        vkDestroyFence(ctx.device(), fence, nullptr);
        vkDestroyCommandPool(ctx.device(), pool, nullptr);
    }
};

ImageData swapRedBlue(ImageData img) {
    uint8_t* p = img.data<uint8_t>();
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        std::swap(p[i * 4], p[i * 4 + 2]);
    return img;
}


// The shadow-map layers the scene's lights make (passes/shadow: one per shadowed directional
// light, six per point light).
uint32_t shadowLayerCount(const Scene& scene) {
    uint32_t layers = 0;
    for (const Light& light : scene.lights)
        if (light.shadow) layers += light.type == Light::Type::Point ? 6 : 1;
    return layers;
}

// ": light L, world to clip [m00 m01 ...]" (column-major, as glm stores it) for a shadow-map
// layer: the projection its texels were rendered with (passes/shadow's plan), so a script's
// reader can find where a point of the scene lands in it.
std::string shadowLayerText(const GpuScene& scene, uint32_t layer) {
    const ShadowPlan plan = planShadows(scene.scene(), scene.worldBounds());
    for (const ShadowPlan::Caster& c : plan.casters)
        if (layer >= c.firstLayer && layer < c.firstLayer + c.faces.size()) {
            const glm::mat4& m = c.faces[layer - c.firstLayer];
            std::string text = ": light " + std::to_string(c.light) + ", world to clip [";
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 4; ++row) {
                    char number[32];
                    std::snprintf(number, sizeof number, "%s%.9g", col + row ? " " : "",
                                  m[col][row]);
                    text += number;
                }
            return text + "]";
        }
    return {};
}

// User and system CPU time of the whole process (all threads), seconds.
double processCpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return double(t.tv_sec) + t.tv_usec * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// --timings: the last frame's GPU time per pass, as texel-render prints them.
void printTimings(const std::vector<PassTiming>& timings) {
    if (timings.empty()) {
        std::printf("GPU timings: not available (no timestamp support, or no frame shown)\n");
        return;
    }
    double total = 0;
    bool approximate = false;
    std::printf("GPU time per pass of the last frame shown:\n");
    for (const PassTiming& t : timings) {
        std::printf("  %-32s %9.3f ms%s\n", t.name.c_str(), t.ms, t.approximate ? "  ~" : "");
        total += t.ms;
        approximate = approximate || t.approximate;
    }
    std::printf("  %-32s %9.3f ms\n", "total", total);
    if (approximate)
        std::printf("  ~ approximate: lavapipe bins draws and rasterizes later, so graphics passes'\n"
                    "    timestamps within one submit misattribute time\n");
}

// Shows the scene's frames in `window` until it is closed (or options.frames are shown).
void showFrames(const ViewerOptions& options, Window& window, Context& ctx) {
    const Scene& scene = options.scene;
    VkSurfaceKHR surface;
    TEXEL_VK(glfwCreateWindowSurface(ctx.instance(), window.window, nullptr, &surface));
    struct SurfaceGuard {
        VkInstance instance;
        VkSurfaceKHR surface;
        ~SurfaceGuard() { vkDestroySurfaceKHR(instance, surface, nullptr); }
    } surfaceGuard{ctx.instance(), surface};

    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window.window, &fbw, &fbh);
    {
        Allocator allocator(ctx);
        Swapchain swapchain(ctx, surface, VkExtent2D{uint32_t(fbw), uint32_t(fbh)});
        // Before the first pipeline: every shader module created from now on is known to it.
        std::unique_ptr<ShaderReload> shaderReload;
        if (!options.shaders.empty())
            shaderReload = std::make_unique<ShaderReload>(options.shaders);
        std::printf("texel-view: preparing %s (uploads and pipelines) ...\n", scene.name.c_str());
        std::fflush(stdout);
        // Direct display where the scene allows, as texel-render does for PNG: the window then
        // shows texel-render's frame byte for byte (the HDR path differs by up to 1/255).
        FrameRendererOptions rendererOptions;
        rendererOptions.directDisplay = true;
        auto renderer = std::make_unique<FrameRenderer>(ctx, allocator, scene, swapchain.format(),
                                                        rendererOptions);
        SceneFileWatch watch(scene, options.overrides);
        FrameSync sync(ctx, swapchain.imageCount());
        Input input{OrbitCamera(scene.camera)};
        installCallbacks(window.window, &input);
        ImGuiSession imgui(window.window);
        SamplerCache samplers(ctx);
        // The viewer's own passes, made again with the renderer when shaders are reloaded.
        auto overlay = std::make_unique<OverlayPass>(ctx, allocator, samplers, swapchain.format());
        auto debugView = std::make_unique<DebugViewPass>(ctx, samplers, swapchain.format());
        GpuTimer timer(ctx);
        ViewerPanel panel;
        panel.visible = !options.noPanel;
        panel.printWidgets = options.printWidgets;

        // A scene the live path cannot reach (other meshes, another scene): a new renderer,
        // made before the old one goes, so a scene that fails to prepare leaves the old one
        // showing. Returns the failure's one line, or empty.
        const auto replaceRenderer = [&](const Scene& next) -> std::string {
            try {
                checkSceneFitsDevice(next, deviceLimits(ctx));
                vkDeviceWaitIdle(ctx.device());
                std::unique_ptr<FrameRenderer> fresh = std::make_unique<FrameRenderer>(
                    ctx, allocator, next, swapchain.format(), rendererOptions);
                renderer = std::move(fresh);
                return {};
            } catch (const InputError& e) {
                std::fprintf(stderr, "texel-view: %s\n", printable(e.what()).c_str());
                return printable(e.what());
            }
        };

        bool vsync = true;
        const auto setVsync = [&](bool on) {
            vsync = on;
            swapchain.setVsync(on);
            sync.resize(swapchain.imageCount());
            panel.presentMode = swapchain.presentModeName();
            std::printf("texel-view: vsync %s (present mode %s)\n", on ? "on" : "off",
                        swapchain.presentModeName());
            std::fflush(stdout);
        };
        if (!options.vsync) setVsync(false);

        auto start = std::chrono::steady_clock::now();
        auto last = start;
        uint32_t frame = 0, framesThisSecond = 0;
        size_t nextStep = 0; // options.script[nextStep] is the next step to take
        bool resized = false, submitted = false;
        bool minimized = false; // iconified: waiting for a restore
        double cpuAt = processCpuSeconds(); // at frame cpuFrame (the script's frametime steps)
        FrameSplit split;                   // since the last frametime step
        uint32_t cpuFrame = 0;
        // A scripted click: pressed at clickFrame, released at the next frame.
        std::optional<ImVec2> click;
        uint32_t clickFrame = 0;
        std::vector<std::filesystem::path> shots; // of the next frame rendered
        bool paused = false;                       // Space; N renders one frame
        std::optional<uint32_t> latencyFrame;      // --latency: the frame that took input
        double latencyInput = 0;                   // ... and when the input came
        while (!glfwWindowShouldClose(window.window) &&
               (options.frames == 0 || frame < options.frames)) {
            glfwPollEvents();
            int w = 0, h = 0;
            glfwGetFramebufferSize(window.window, &w, &h);
            // Minimized: a 0x0 framebuffer (Windows), or iconified by the window manager (X11
            // keeps the size; GLFW follows the ICCCM WM_STATE and calls back). Nothing is
            // rendered or presented until an event restores it; the swapchain is then made
            // again, since the surface may have changed meanwhile.
            if (w == 0 || h == 0 || input.iconified) {
                if (!minimized) {
                    std::printf("texel-view: frame %u: minimized, waiting\n", frame);
                    std::fflush(stdout);
                    minimized = true;
                }
                glfwWaitEvents();
                continue;
            }
            if (minimized) {
                std::printf("texel-view: frame %u: restored (%dx%d)\n", frame, w, h);
                std::fflush(stdout);
                minimized = false;
                resized = true;
            }
            if (resized || uint32_t(w) != swapchain.extent().width ||
                uint32_t(h) != swapchain.extent().height) {
                swapchain.recreate(VkExtent2D{uint32_t(w), uint32_t(h)});
                sync.resize(swapchain.imageCount());
                resized = false;
            }
            split.mark = FrameSplit::Clock::now();
            TEXEL_VK(vkWaitForFences(ctx.device(), 1, &sync.fence, VK_TRUE, UINT64_MAX));
            split.lap(split.fence);
            ++split.frames;
            // --latency: the frame that took the input is rendered and presented now.
            if (latencyFrame) {
                const double done = wallSeconds();
                std::printf("texel-view: latency: input at %.6f, frame %u done at %.6f: %.1f ms "
                            "after the input callback\n",
                            latencyInput, *latencyFrame, done, (done - latencyInput) * 1000.0);
                std::fflush(stdout);
                latencyFrame.reset();
            }
            const auto now = std::chrono::steady_clock::now();
            if (submitted) // the frame before: its wall time and its passes' GPU times
                panel.addFrame(std::chrono::duration<double, std::milli>(now - last).count(),
                               timer.results());
            submitted = false;
            last = now;

            // Input and live changes, with no frame in flight: the script's steps for this
            // frame, then keys, then the panel.
            bool cameraChanged = false, resetCamera = false;
            std::vector<int> keys = std::exchange(input.keys, {});
            const double inputAt = std::exchange(input.firstEvent, 0.0);
            bool stepOnce = false;
            for (; nextStep < options.script.size() && options.script[nextStep].frame <= frame;
                 ++nextStep) {
                const ScriptStep& step = options.script[nextStep];
                switch (step.action) {
                case ScriptAction::Changes: {
                    ChangeResult r;
                    try {
                        r = renderer->apply(step.changes);
                    } catch (const InputError& e) {
                        throw InputError(step.where + ": " + e.what());
                    }
                    printChange("frame " + std::to_string(frame) + " " + joined(step.changes), r);
                    cameraChanged = cameraChanged || r.plan.camera;
                    break;
                }
                case ScriptAction::Key: keys.push_back(step.key); break;
                case ScriptAction::Click:
                    click = ImVec2(float(step.x), float(step.y));
                    clickFrame = frame;
                    break;
                case ScriptAction::Drag: input.orbit.drag(step.x, step.y); break;
                case ScriptAction::Screenshot: shots.push_back(step.file); break;
                case ScriptAction::Resize:
                    glfwSetWindowSize(window.window, int(step.x), int(step.y));
                    break;
                case ScriptAction::Minimize:
                    // A request to the window manager: its answer (WM_STATE) is awaited here for
                    // up to 2 s, so the loop waits from the next frame on. Without a window
                    // manager nothing happens.
                    glfwIconifyWindow(window.window);
                    for (int i = 0; i < 40 && !input.iconified; ++i)
                        glfwWaitEventsTimeout(0.05);
                    break;
                case ScriptAction::Memory:
                    std::printf("texel-view: frame %u: resident %llu kB\n", frame,
                                (unsigned long long)residentKilobytes());
                    std::fflush(stdout);
                    break;
                case ScriptAction::FrameTime: {
                    // And the process's CPU time (every thread: llvmpipe's rasterizers too) per
                    // frame since the last such step: the work a frame takes, which a loaded
                    // machine stretches much less than the wall time.
                    const double cpu = processCpuSeconds();
                    std::printf("texel-view: frame %u: mean frame time of the last 60: %.3f ms "
                                "(CPU %.3f ms a frame over frames %u-%u)\n",
                                frame, panel.meanFrameMs(60),
                                frame > cpuFrame ? (cpu - cpuAt) * 1000.0 / (frame - cpuFrame) : 0.0,
                                cpuFrame, frame ? frame - 1 : 0);
                    split.print();
                    split = FrameSplit{1, split.mark}; // this frame from here on
                    std::fflush(stdout);
                    cpuAt = cpu, cpuFrame = frame;
                    break;
                }
                case ScriptAction::View:
                    try {
                        DebugViewPass::checkSource(step.view, renderer->gpuScene(),
                                                   shadowLayerCount(renderer->gpuScene().scene()));
                    } catch (const InputError& e) {
                        throw InputError(step.where + ": " + e.what());
                    }
                    panel.debug = step.view;
                    std::printf("texel-view: frame %u: view %s%s\n", frame,
                                describe(step.view).c_str(),
                                step.view.view == DebugView::Shadow
                                    ? shadowLayerText(renderer->gpuScene(), step.view.layer).c_str()
                                    : "");
                    std::fflush(stdout);
                    break;
                case ScriptAction::Wait:
                    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(step.x));
                    break;
                }
            }
            for (int key : keys) {
                const KeyEffects e =
                    handleKey(*renderer, panel, window.window, key, input.orbit.camera());
                if (e.screenshot) shots.push_back(nextScreenshotPath(renderer->gpuScene().scene()));
                resetCamera = resetCamera || e.resetCamera;
                paused = paused != e.togglePause;
                stepOnce = stepOnce || e.step;
                if (e.toggleVsync) setVsync(!vsync);
            }
            // The scene file changed on disk: live when it can be (the same meshes), else a new
            // renderer; a file that does not load keeps the scene shown, with its error.
            if (std::optional<Scene> next = watch.changed(panel, renderer->camera())) {
                try {
                    printChange("reload " + next->file.string(), renderer->applyScene(*next));
                    panel.setStatus("reloaded " + next->file.filename().string());
                } catch (const InputError&) {
                    const std::string error = replaceRenderer(*next);
                    std::printf("texel-view: reload %s: %s\n", next->file.string().c_str(),
                                error.empty() ? "a new renderer (the meshes changed)"
                                              : error.c_str());
                    panel.setStatus(error.empty() ? "reloaded " + next->file.filename().string() +
                                                        " (new renderer)"
                                                  : "");
                    panel.setResult(error);
                }
                cameraChanged = true;
            }
            // Shader sources edited: all that read the file compiled again, then the renderer
            // and the viewer's own passes made again over them; a compile error keeps them all
            // (and their pipelines).
            if (shaderReload) {
                const bool waited = std::any_of(
                    options.script.begin(), options.script.end(), [&](const ScriptStep& s) {
                        return s.action == ScriptAction::Wait && s.frame == frame;
                    });
                switch (shaderReload->poll(waited)) {
                case ShaderReload::Outcome::None: break;
                case ShaderReload::Outcome::Failed:
                    if (shaderReload->error() != panel.shaderError()) {
                        std::fprintf(stderr, "texel-view: %s (the previous pipelines keep "
                                             "rendering)\n",
                                     printable(shaderReload->error()).c_str());
                        std::fflush(stderr);
                    }
                    panel.setShaderError(shaderReload->error());
                    break;
                case ShaderReload::Outcome::Reloaded: {
                    const auto t0 = std::chrono::steady_clock::now();
                    std::string error;
                    try {
                        // Every pipeline of the frame: the viewer's own (panel, debug view) made
                        // first and kept only if the renderer's are made too (all or none).
                        vkDeviceWaitIdle(ctx.device());
                        auto nextOverlay = std::make_unique<OverlayPass>(ctx, allocator, samplers,
                                                                         swapchain.format());
                        auto nextDebugView =
                            std::make_unique<DebugViewPass>(ctx, samplers, swapchain.format());
                        error = replaceRenderer(renderer->gpuScene().scene());
                        if (error.empty()) {
                            overlay = std::move(nextOverlay);
                            debugView = std::move(nextDebugView);
                        }
                    } catch (const Error& e) { // a pipeline the device refused
                        error = printable(e.what());
                    }
                    if (!error.empty()) {
                        shaderReload->revert(error);
                        std::fprintf(stderr, "texel-view: shader reload: %s (the previous "
                                             "pipelines keep rendering)\n", error.c_str());
                    }
                    const Camera shown = input.orbit.camera();
                    panel.setShaderError(error);
                    std::string names;
                    for (const std::string& n : shaderReload->reloaded())
                        names += (names.empty() ? "" : ", ") + n;
                    std::printf("texel-view: frame %u: shaders reloaded (%s): %s, %.0f ms\n",
                                frame, names.c_str(),
                                error.empty() ? "pipelines made again" : error.c_str(),
                                std::chrono::duration<double, std::milli>(
                                    std::chrono::steady_clock::now() - t0)
                                    .count());
                    std::fflush(stdout);
                    renderer->setCamera(shown);
                    break;
                }
                }
            }
            // Paused: nothing is rendered, the last frame stays on screen (and in its
            // screenshot's file), and the script waits.
            if (paused && !stepOnce) {
                glfwWaitEventsTimeout(0.05);
                continue;
            }

            ImGui_ImplGlfw_NewFrame();
            if (click) { // after the backend, which reads the real cursor and buttons
                ImGuiIO& io = ImGui::GetIO();
                io.MousePos = *click;
                io.MouseDown[0] = frame == clickFrame;
                if (frame != clickFrame) click.reset();
            }
            ImGui::NewFrame();
            panel.catalog = debugCatalog(renderer->gpuScene(),
                                         shadowLayerCount(renderer->gpuScene().scene()));
            const PanelEdits edits = panel.draw(renderer->gpuScene().scene());
            ImGui::Render();
            if (!edits.changes.empty()) {
                const std::string error = tryApply(*renderer, "panel", edits.changes);
                panel.setResult(error);
                for (const std::string& e : edits.changes)
                    cameraChanged = cameraChanged || (error.empty() && e.rfind("camera.", 0) == 0);
            }
            if (!edits.technique.empty())
                panel.setResult(
                    trySwitch(*renderer, "panel", panel.selectedMesh, edits.technique));
            if (edits.reload) watch.force(); // read at the next frame
            if (!edits.scene.empty()) {
                // A built-in scene, with the command line's --set options where they apply.
                try {
                    Scene next = loadScene(edits.scene, options.overrides);
                    checkTechniques(next);
                    const std::string error = replaceRenderer(next);
                    panel.setResult(error);
                    if (error.empty()) {
                        watch = SceneFileWatch(next, options.overrides);
                        panel.selectedMesh = 0;
                        resetCamera = true;
                        std::printf("texel-view: panel: scene %s\n", edits.scene.c_str());
                        glfwSetWindowTitle(window.window, ("texel-view — " + next.name).c_str());
                    }
                } catch (const InputError& e) {
                    panel.setResult(printable(e.what()));
                }
            }
            if (panel.takeCameraReset() || resetCamera) {
                input.orbit = OrbitCamera(renderer->gpuScene().scene().camera);
            } else if (cameraChanged) {
                input.orbit = OrbitCamera(renderer->camera());
            }

            split.lap(split.prepare);
            uint32_t index = 0;
            VkResult acquire = vkAcquireNextImageKHR(ctx.device(), swapchain.handle(), UINT64_MAX,
                                                     sync.acquired, VK_NULL_HANDLE, &index);
            if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
                resized = true;
                continue; // the steps taken stay taken; the shots wait for the next frame
            }
            TEXEL_VK(acquire);
            split.lap(split.acquire);
            TEXEL_VK(vkResetFences(ctx.device(), 1, &sync.fence));

            const bool lastFrame = options.frames && frame + 1 == options.frames;
            if (lastFrame && !options.screenshot.empty()) shots.push_back(options.screenshot);
            renderer->setCamera(input.orbit.camera());
            RenderGraph graph;
            // The acquire semaphore is waited at colour output, so the layout change from
            // UNDEFINED must come after that stage.
            ImageState acquired{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                                VK_IMAGE_LAYOUT_UNDEFINED};
            ImageHandle target = graph.importImage("swapchain", swapchain.image(index), acquired);
            ImageHandle hdr, depth;
            FrameRenderer::FrameShared shared;
            ImageHandle display =
                renderer->addFrame(graph, swapchain.extent(), target, &hdr, &depth, &shared);
            // A scene replaced since the source was picked may lack it: the final picture then.
            try {
                DebugViewPass::checkSource(panel.debug, renderer->gpuScene(),
                                           shadowLayerCount(renderer->gpuScene().scene()));
            } catch (const InputError&) {
                panel.debug = DebugSource{};
            }
            const ImageHandle frameDisplay = display;
            display = debugView->record(graph, panel.debug, display,
                                        DebugInputs{hdr, depth, shared.shadowMaps, &shared.scene},
                                        renderer->gpuScene(), renderer->camera());
            // The panel draws in the rendering of the pass before it: with direct display that
            // pass rendered the display with the main view's depth, so the panel declares it too.
            const bool withDepth = display == frameDisplay && renderer->drawsDisplayDirectly();
            display = overlay->record(graph, display, *ImGui::GetDrawData(),
                                      withDepth ? depth : ImageHandle{});
            std::unique_ptr<Readback> shot;
            if (!shots.empty())
                shot = std::make_unique<Readback>(allocator, graph, display,
                                                  swapchain.image(index).desc, "screenshot");
            graph.exportImage(display, Access::Present);

            TEXEL_VK(vkResetCommandBuffer(sync.cmd, 0));
            VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
            TEXEL_VK(vkBeginCommandBuffer(sync.cmd, &begin));
            {
                NoPipelineCreation noCompiles("texel-view's frame recording");
                graph.execute(ctx, allocator, sync.cmd, timer.available() ? &timer : nullptr);
            }
            TEXEL_VK(vkEndCommandBuffer(sync.cmd));

            VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
            wait.semaphore = sync.acquired;
            wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
            VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
            signal.semaphore = sync.rendered[index];
            signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
            VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
            cmdInfo.commandBuffer = sync.cmd;
            VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
            submit.waitSemaphoreInfoCount = 1;
            submit.pWaitSemaphoreInfos = &wait;
            submit.commandBufferInfoCount = 1;
            submit.pCommandBufferInfos = &cmdInfo;
            submit.signalSemaphoreInfoCount = 1;
            submit.pSignalSemaphoreInfos = &signal;
            split.lap(split.record);
            TEXEL_VK(vkQueueSubmit2(ctx.queue(), 1, &submit, sync.fence));
            split.lap(split.submit);
            submitted = true;
            if (options.latency && inputAt > 0) latencyFrame = frame, latencyInput = inputAt;

            VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
            present.waitSemaphoreCount = 1;
            present.pWaitSemaphores = &sync.rendered[index];
            VkSwapchainKHR sc = swapchain.handle();
            present.swapchainCount = 1;
            present.pSwapchains = &sc;
            present.pImageIndices = &index;
            VkResult presented = vkQueuePresentKHR(ctx.queue(), &present);
            split.lap(split.present);
            if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
                resized = true;
            else
                TEXEL_VK(presented);

            if (shot) {
                TEXEL_VK(vkWaitForFences(ctx.device(), 1, &sync.fence, VK_TRUE, UINT64_MAX));
                ImageData image = shot->result();
                if (swapchain.format() == VK_FORMAT_B8G8R8A8_SRGB ||
                    swapchain.format() == VK_FORMAT_B8G8R8A8_UNORM)
                    image = swapRedBlue(std::move(image));
                for (const std::filesystem::path& path : shots) {
                    saveImage(path, image); // atomic: a temporary renamed over the target
                    std::printf("texel-view: screenshot %s (frame %u)\n", path.string().c_str(),
                                frame);
                }
                std::fflush(stdout);
                shots.clear();
            }
            ++frame;
            ++framesThisSecond;
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (seconds >= 1.0) {
                const std::string title = "texel-view — " + renderer->gpuScene().scene().name + " — " +
                                          std::to_string(int(framesThisSecond / seconds + 0.5)) +
                                          " fps";
                glfwSetWindowTitle(window.window, title.c_str());
                start = std::chrono::steady_clock::now();
                framesThisSecond = 0;
            }
        }
        vkDeviceWaitIdle(ctx.device());
        if (options.timings) printTimings(submitted ? timer.results() : std::vector<PassTiming>{});
    }
}

} // namespace

int runViewer(const ViewerOptions& options) {
    glfwSetErrorCallback([](int, const char* text) { lastGlfwError() = text ? text : ""; });
    if (!glfwInit()) throw Error("GLFW could not initialize: " + glfwError());
    struct GlfwTerminate {
        ~GlfwTerminate() { glfwTerminate(); }
    } terminate;
    if (!glfwVulkanSupported()) throw Error("GLFW found no Vulkan loader");

    ContextOptions ctxOptions;
    ctxOptions.validation = options.validate;
    ctxOptions.deviceName = options.device;
    ctxOptions.swapchain = true;
    uint32_t extCount = 0;
    const char** exts = glfwGetRequiredInstanceExtensions(&extCount);
    for (uint32_t i = 0; i < extCount; ++i)
        ctxOptions.instanceExtensions.emplace_back(exts[i]);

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
