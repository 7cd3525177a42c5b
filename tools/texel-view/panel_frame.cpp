#include "tools/texel-view/panel_frame.h"

#include "engine/core/error.h"
#include "engine/scene/scene_loader.h"
#include "passes/technique.h"
#include "tools/texel-view/shadow_layers.h"
#include "tools/texel-view/viewer_keys.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <cstdio>

namespace texel {
namespace {

// A built-in scene, with the command line's --set options where they apply.
void showBuiltInScene(ViewerSession& s, const std::string& name, FrameRequests& requests) {
    try {
        Scene next = loadScene(name, s.options.overrides);
        checkTechniques(next);
        const std::string error = s.replaceRenderer(next);
        s.panel.setResult(error);
        if (error.empty()) {
            s.watch = SceneFileWatch(next, s.options.overrides);
            s.panel.selectedMesh = 0;
            requests.resetCamera = true;
            std::printf("texel-view: panel: scene %s\n", name.c_str());
            glfwSetWindowTitle(s.window, ("texel-view — " + next.name).c_str());
        }
    } catch (const InputError& e) {
        s.panel.setResult(printable(e.what()));
    }
}

} // namespace

void drawPanel(ViewerSession& s, ScriptRunner& script, uint32_t frame, FrameRequests& requests) {
    ImGui_ImplGlfw_NewFrame();
    script.pressClick(frame); // after the backend, which reads the real cursor and buttons
    ImGui::NewFrame();
    ViewerPanel& panel = s.panel;
    panel.catalog = debugCatalog(s.renderer->gpuScene(), shadowLayerCount(s.scene()));
    panel.counts = drawCounts(s.renderer->gpuScene());
    const PanelEdits edits = panel.draw(s.scene());
    ImGui::Render();

    if (!edits.changes.empty()) {
        const std::string error = tryApply(*s.renderer, "panel", edits.changes);
        panel.setResult(error);
        for (const std::string& e : edits.changes)
            requests.cameraChanged =
                requests.cameraChanged || (error.empty() && e.rfind("camera.", 0) == 0);
    }
    if (!edits.technique.empty())
        panel.setResult(trySwitch(*s.renderer, "panel", panel.selectedMesh, edits.technique));
    if (edits.reload) s.watch.force(); // read at the next frame
    if (!edits.scene.empty()) showBuiltInScene(s, edits.scene, requests);
}

} // namespace texel
