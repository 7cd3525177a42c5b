#include "tools/texel-view/viewer_session.h"

#include "engine/core/error.h"
#include "engine/render/device_budget.h"

#include <cstdio>

namespace texel {
namespace {

// Direct display where the scene allows, as texel-render does for PNG: the window then shows
// texel-render's frame byte for byte (the HDR path differs by up to 1/255).
FrameRendererOptions directDisplay() {
    FrameRendererOptions options;
    options.directDisplay = true;
    return options;
}

std::unique_ptr<ShaderReload> watchShaders(const std::string& folder) {
    return folder.empty() ? nullptr : std::make_unique<ShaderReload>(folder);
}

std::unique_ptr<FrameRenderer> firstRenderer(Context& ctx, Allocator& allocator, const Scene& scene,
                                             VkFormat format, const FrameRendererOptions& options) {
    std::printf("texel-view: preparing %s (uploads and pipelines) ...\n", scene.name.c_str());
    std::fflush(stdout);
    return std::make_unique<FrameRenderer>(ctx, allocator, scene, format, options);
}

} // namespace

ViewerSession::ViewerSession(const ViewerOptions& options, Context& ctx, GLFWwindow* window,
                             VkSurfaceKHR surface)
    : options(options), ctx(ctx), window(window), allocator(ctx), presenter(ctx, window, surface),
      // Before the first pipeline: every shader module created from now on is known to it.
      shaderReload(watchShaders(options.shaders)), rendererOptions(directDisplay()),
      renderer(firstRenderer(ctx, allocator, options.scene, presenter.swapchain().format(),
                             rendererOptions)),
      watch(options.scene, options.overrides), input(window, options.scene.camera), imgui(window),
      samplers(ctx), overlay(std::make_unique<OverlayPass>(ctx, allocator, samplers,
                                                           presenter.swapchain().format())),
      debugView(std::make_unique<DebugViewPass>(ctx, samplers, presenter.swapchain().format())),
      timer(ctx) {
    panel.visible = !options.noPanel;
    panel.printWidgets = options.printWidgets;
}

ViewerSession::~ViewerSession() {
    vkDeviceWaitIdle(ctx.device());
}

std::string ViewerSession::replaceRenderer(const Scene& next) {
    try {
        checkSceneFitsDevice(next, deviceLimits(ctx));
        vkDeviceWaitIdle(ctx.device());
        std::unique_ptr<FrameRenderer> fresh = std::make_unique<FrameRenderer>(
            ctx, allocator, next, presenter.swapchain().format(), rendererOptions);
        renderer = std::move(fresh);
        return {};
    } catch (const InputError& e) {
        std::fprintf(stderr, "texel-view: %s\n", printable(e.what()).c_str());
        return printable(e.what());
    }
}

std::string ViewerSession::remakePipelines() {
    try {
        vkDeviceWaitIdle(ctx.device());
        const VkFormat format = presenter.swapchain().format();
        auto nextOverlay = std::make_unique<OverlayPass>(ctx, allocator, samplers, format);
        auto nextDebugView = std::make_unique<DebugViewPass>(ctx, samplers, format);
        // The scene is read before the renderer holding it is replaced.
        const std::string error = replaceRenderer(scene());
        if (error.empty()) {
            overlay = std::move(nextOverlay);
            debugView = std::move(nextDebugView);
        }
        return error;
    } catch (const Error& e) { // a pipeline the device refused
        return printable(e.what());
    }
}

void ViewerSession::setVsync(bool on) {
    presenter.setVsync(on);
    panel.presentMode = presenter.swapchain().presentModeName();
}

} // namespace texel
