#pragma once
// texel-view's long-lived objects for one window, made in the order they need each other (the
// shader watch before the first pipeline, the input callbacks before ImGui's backend) and
// released in the reverse one once the device has finished the frame in flight; and the changes
// that make some of them again (another scene, shaders edited, vsync).
#include "engine/graph/gpu_timer.h"
#include "engine/memory/allocator.h"
#include "engine/resources/sampler_cache.h"
#include "passes/frame/frame_renderer.h"
#include "tools/texel-view/debug_view_pass.h"
#include "tools/texel-view/overlay_pass.h"
#include "tools/texel-view/scene_file_watch.h"
#include "tools/texel-view/shader_reload.h"
#include "tools/texel-view/viewer.h"
#include "tools/texel-view/viewer_input.h"
#include "tools/texel-view/viewer_panel.h"
#include "tools/texel-view/viewer_window.h"
#include "tools/texel-view/window_presenter.h"

#include <memory>
#include <string>

struct GLFWwindow;

namespace texel {

struct ViewerSession {
    // Prints "texel-view: preparing SCENE (uploads and pipelines) ..." before the renderer is
    // made: the window stays black while it is.
    ViewerSession(const ViewerOptions& options, Context& ctx, GLFWwindow* window,
                  VkSurfaceKHR surface);
    ~ViewerSession(); // waits for the device before anything is released
    ViewerSession(const ViewerSession&) = delete;
    ViewerSession& operator=(const ViewerSession&) = delete;

    // The scene shown: the renderer's (the command line's, or one picked or reloaded since).
    const Scene& scene() const { return renderer->gpuScene().scene(); }

    // A scene the live path cannot reach (other meshes, another scene): a new renderer, made
    // before the old one goes, so a scene that fails to prepare leaves the old one showing.
    // Returns the failure's one line (also printed), or empty.
    std::string replaceRenderer(const Scene& next);
    // After a shader reload: every pipeline of the frame made again, the viewer's own (panel,
    // debug view) first and kept only if the renderer's are made too (all or none). Returns the
    // failure's one line, or empty.
    std::string remakePipelines();
    // vsync on or off (the swapchain made again), shown in the panel.
    void setVsync(bool on);

    const ViewerOptions& options;
    Context& ctx;
    GLFWwindow* window;
    Allocator allocator;
    WindowPresenter presenter;
    std::unique_ptr<ShaderReload> shaderReload; // null without --shaders
    FrameRendererOptions rendererOptions;
    std::unique_ptr<FrameRenderer> renderer;
    SceneFileWatch watch;
    Input input;
    ImGuiSession imgui;
    SamplerCache samplers;
    // The viewer's own passes, made again with the renderer when shaders are reloaded.
    std::unique_ptr<OverlayPass> overlay;
    std::unique_ptr<DebugViewPass> debugView;
    GpuTimer timer;
    ViewerPanel panel;
};

} // namespace texel
