#include "tools/texel-view/viewer.h"

#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "engine/render/upload.h"
#include "engine/vk/check.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tools/texel-view/orbit_camera.h"
#include "tools/texel-view/swapchain.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <utility>

namespace texel {
namespace {

struct Input {
    OrbitCamera orbit;
    bool dragging = false;
    double lastX = 0, lastY = 0;
    std::vector<int> keys; // live-change keys pressed since the last frame (T, A)
};

void installCallbacks(GLFWwindow* window, Input* input) {
    glfwSetWindowUserPointer(window, input);
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        if (button == GLFW_MOUSE_BUTTON_LEFT) in->dragging = action == GLFW_PRESS;
        glfwGetCursorPos(w, &in->lastX, &in->lastY);
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        if (in->dragging) in->orbit.drag(x - in->lastX, y - in->lastY);
        in->lastX = x, in->lastY = y;
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        static_cast<Input*>(glfwGetWindowUserPointer(w))->orbit.zoom(dy);
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action != GLFW_PRESS) return;
        if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
        if (key == GLFW_KEY_T || key == GLFW_KEY_A)
            static_cast<Input*>(glfwGetWindowUserPointer(w))->keys.push_back(key);
    });
}

// GLFW's lifetime, window and surface, released in the right order.
struct Window {
    GLFWwindow* window = nullptr;
    Window(uint32_t w, uint32_t h, const std::string& title) {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window = glfwCreateWindow(int(w), int(h), title.c_str(), nullptr, nullptr);
        if (!window) throw Error("could not open a window (is DISPLAY set? try xvfb-run)");
    }
    ~Window() { glfwDestroyWindow(window); }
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

void printChange(const std::string& what, const ChangeResult& r) {
    std::printf("texel-view: %s: %s change, %llu pipelines created, %u upload graphs, %.2f ms\n",
                what.c_str(), changeKindName(r.plan.kind),
                (unsigned long long)r.pipelinesCreated, r.uploadGraphs, r.milliseconds);
    std::fflush(stdout);
}

// The live-change keys: T gives every mesh the next technique (in texel-render --list's order)
// that accepts all of them; A raises every material's ambient by 0.1 (back to 0 past 1).
// A refused change prints its one line and changes nothing.
void applyKey(FrameRenderer& renderer, int key) {
    const Scene& scene = renderer.gpuScene().scene();
    if (scene.meshes.empty()) return;
    const Material& first = scene.meshes[0].material;
    if (key == GLFW_KEY_A) {
        const float ambient = first.ambient + 0.1f > 1.0001f ? 0.0f : first.ambient + 0.1f;
        const std::string change = "material.ambient=" + std::to_string(ambient);
        try {
            printChange("A: " + change, renderer.apply({change}));
        } catch (const InputError& e) {
            std::fprintf(stderr, "texel-view: A: %s\n", printable(e.what()).c_str());
        }
        return;
    }
    const std::vector<TechniqueInfo>& list = techniques();
    size_t at = 0;
    while (at < list.size() && list[at].name != first.technique)
        ++at;
    for (size_t step = 1; step < list.size(); ++step) {
        const std::string change = "material.technique=" + list[(at + step) % list.size()].name;
        try {
            printChange("T: " + change, renderer.apply({change}));
            return;
        } catch (const InputError& e) {
            std::fprintf(stderr, "texel-view: T: %s\n", printable(e.what()).c_str());
        }
    }
}

ImageData swapRedBlue(ImageData img) {
    uint8_t* p = img.data<uint8_t>();
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        std::swap(p[i * 4], p[i * 4 + 2]);
    return img;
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
        FrameRenderer renderer(ctx, allocator, scene, swapchain.format());
        FrameSync sync(ctx, swapchain.imageCount());
        Input input{OrbitCamera(scene.camera)};
        installCallbacks(window.window, &input);

        auto start = std::chrono::steady_clock::now();
        uint32_t frame = 0, framesThisSecond = 0;
        size_t nextStep = 0; // options.script[nextStep] is the next batch to apply
        bool resized = false;
        while (!glfwWindowShouldClose(window.window) &&
               (options.frames == 0 || frame < options.frames)) {
            glfwPollEvents();
            int w = 0, h = 0;
            glfwGetFramebufferSize(window.window, &w, &h);
            if (w == 0 || h == 0) { // minimized
                glfwWaitEvents();
                continue;
            }
            if (resized || uint32_t(w) != swapchain.extent().width ||
                uint32_t(h) != swapchain.extent().height) {
                swapchain.recreate(VkExtent2D{uint32_t(w), uint32_t(h)});
                sync.resize(swapchain.imageCount());
                resized = false;
            }
            TEXEL_VK(vkWaitForFences(ctx.device(), 1, &sync.fence, VK_TRUE, UINT64_MAX));
            uint32_t index = 0;
            VkResult acquire = vkAcquireNextImageKHR(ctx.device(), swapchain.handle(), UINT64_MAX,
                                                     sync.acquired, VK_NULL_HANDLE, &index);
            if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
                resized = true;
                continue;
            }
            TEXEL_VK(acquire);
            TEXEL_VK(vkResetFences(ctx.device(), 1, &sync.fence));

            // Live changes, with no frame in flight: the script's for this frame, then keys.
            bool cameraChanged = false;
            for (; nextStep < options.script.size() && options.script[nextStep].frame <= frame;
                 ++nextStep) {
                const ScriptStep& step = options.script[nextStep];
                ChangeResult r;
                try {
                    r = renderer.apply(step.changes);
                } catch (const InputError& e) {
                    throw InputError(step.where + ": " + e.what());
                }
                std::string what = "frame " + std::to_string(frame);
                for (const std::string& c : step.changes)
                    what += " " + c;
                printChange(what, r);
                cameraChanged = cameraChanged || r.plan.camera;
            }
            for (int key : std::exchange(input.keys, {}))
                applyKey(renderer, key);
            if (cameraChanged) input.orbit = OrbitCamera(renderer.camera());

            const bool last = options.frames && frame + 1 == options.frames;
            renderer.setCamera(input.orbit.camera());
            RenderGraph graph;
            // The acquire semaphore is waited at colour output, so the layout change from
            // UNDEFINED must come after that stage.
            ImageState acquired{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                                VK_IMAGE_LAYOUT_UNDEFINED};
            ImageHandle target = graph.importImage("swapchain", swapchain.image(index), acquired);
            ImageHandle display = renderer.addFrame(graph, swapchain.extent(), target);
            std::unique_ptr<Readback> shot;
            if (last && !options.screenshot.empty())
                shot = std::make_unique<Readback>(allocator, graph, display,
                                                  swapchain.image(index).desc, "screenshot");
            graph.exportImage(display, Access::Present);

            TEXEL_VK(vkResetCommandBuffer(sync.cmd, 0));
            VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
            TEXEL_VK(vkBeginCommandBuffer(sync.cmd, &begin));
            graph.execute(ctx, allocator, sync.cmd);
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
            TEXEL_VK(vkQueueSubmit2(ctx.queue(), 1, &submit, sync.fence));

            VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
            present.waitSemaphoreCount = 1;
            present.pWaitSemaphores = &sync.rendered[index];
            VkSwapchainKHR sc = swapchain.handle();
            present.swapchainCount = 1;
            present.pSwapchains = &sc;
            present.pImageIndices = &index;
            VkResult presented = vkQueuePresentKHR(ctx.queue(), &present);
            if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
                resized = true;
            else
                TEXEL_VK(presented);

            if (shot) {
                TEXEL_VK(vkWaitForFences(ctx.device(), 1, &sync.fence, VK_TRUE, UINT64_MAX));
                ImageData image = shot->result();
                if (swapchain.format() == VK_FORMAT_B8G8R8A8_SRGB)
                    image = swapRedBlue(std::move(image));
                saveImage(options.screenshot, image);
            }
            ++frame;
            ++framesThisSecond;
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (seconds >= 1.0) {
                const std::string title = "texel-view — " + scene.name + " — " +
                                          std::to_string(int(framesThisSecond / seconds + 0.5)) +
                                          " fps";
                glfwSetWindowTitle(window.window, title.c_str());
                start = std::chrono::steady_clock::now();
                framesThisSecond = 0;
            }
        }
        vkDeviceWaitIdle(ctx.device());
    }
}

} // namespace

int runViewer(const ViewerOptions& options) {
    if (!glfwInit()) throw Error("GLFW could not initialize (no display? try xvfb-run)");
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
        showFrames(options, window, ctx);
    } // the device is destroyed here: the layer reports any Vulkan object left alive
    if (options.validate && validation->anyProblems()) {
        std::fprintf(stderr, "texel-view: %s\n", validation->summary().c_str());
        return 1;
    }
    return 0;
}

} // namespace texel
