#pragma once
// texel-view's ImGui panel: the selected mesh's technique and every parameter that technique
// declares (param_widgets.h), a few shared material keys, exposure, camera and lights, and the
// frame's GPU timings; plus the key list (H / F1). Every edit becomes a KEY=VALUE change in
// --set's syntax that the viewer applies with FrameRenderer::apply before the next frame, so
// the panel can set exactly what a scene file or --set can, checked the same way.
#include "engine/graph/gpu_timer.h"
#include "engine/scene/scene.h"
#include "tools/texel-view/debug_view_pass.h"
#include "tools/texel-view/panel_cover.h"

#include <deque>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace texel {

// One frame's edits: `changes` as one batch for FrameRenderer::apply, and a technique picked for
// the selected mesh (switched with technique_switch.h, which keeps the shared parameters).
struct PanelEdits {
    std::vector<std::string> changes;
    std::string technique;
    std::string scene;   // a built-in scene picked: shown with a new renderer
    bool reload = false; // "reload" pressed: the scene file read again now
    bool empty() const { return changes.empty() && technique.empty() && scene.empty() && !reload; }
};

// The main view's draws and their triangles (index counts / 3), shown under the timings.
struct DrawCounts {
    uint32_t draws = 0;
    uint64_t triangles = 0;
};
DrawCounts drawCounts(const GpuScene& scene);

class ViewerPanel {
  public:
    bool visible = true; // F2
    bool help = false;   // H / F1
    // --print-widgets: print each widget's rectangle ("texel-view: widget KEY X Y W H") the first
    // time it is drawn: the parameters by their keys, "Scene header", "scene" (the picker).
    bool printWidgets = false;
    uint32_t selectedMesh = 0;
    std::string presentMode = "fifo"; // shown under the timings
    DebugSource debug;                // G, the panel's "view", the script's "view"
    DebugCatalog catalog; // what the debug view can show (the viewer sets it each frame)
    DrawCounts counts;    // the frame's draws and triangles (the viewer sets it each frame)

    // Draws the panel and help windows (between ImGui::NewFrame and ImGui::Render) for `scene`,
    // the renderer's current one; returns this frame's edits.
    PanelEdits draw(const Scene& scene);

    // The part of the framebuffer (`extent`, ImGui's display scaled by `scale`) that the panel
    // drawn last leaves visible, when it is opaque and docked to an edge (panel_cover.h);
    // none when it is hidden, collapsed or floating.
    std::optional<VkRect2D> visibleArea(VkExtent2D extent, float scaleX = 1,
                                        float scaleY = 1) const;
    // With printWidgets, prints the part of the window the frame draws when it changes
    // ("texel-view: frame drawn in X Y W H", or "... drawn whole").
    void printVisible(const std::optional<VkRect2D>& visible);

    // What the last batch did: a refused change's one line (shown in red until the next change),
    // or empty.
    void setResult(const std::string& error) { error_ = error; }
    void addFrame(double frameMs, std::vector<PassTiming> passes);
    // The mean wall time of the last `frames` frames (fewer when fewer were shown), ms.
    double meanFrameMs(size_t frames) const;
    bool takeCameraReset() { return std::exchange(resetCamera_, false); }
    // A line under the timings (the scene file's reload), until replaced.
    void setStatus(const std::string& status) { status_ = status; }
    // A shader that does not compile (hot reload), shown until one compiles; empty for none.
    void setShaderError(const std::string& error) { shaderError_ = error; }
    const std::string& shaderError() const { return shaderError_; }

  private:
    void meshSection(const Scene& scene, PanelEdits& edits);
    void sceneSection(const Scene& scene, PanelEdits& edits);
    void timingSection(const Scene& scene);
    void debugViewSection();
    void helpWindow();

    // KEY when printWidgets and KEY was not printed yet, else empty.
    std::string layoutKey(const std::string& key);

    std::string error_, status_, shaderError_;
    std::set<std::string> printed_;
    std::deque<float> frameMs_; // the last frames' wall times, oldest first
    std::vector<PassTiming> passes_;
    bool resetCamera_ = false;
    std::optional<CoverRect> cover_; // the panel window's rectangle (ImGui units), when drawn open
    bool docked_ = false;            // at the left edge, the display's whole height
    std::optional<std::string> visiblePrinted_; // printVisible's last line
    float dockedWidth_ = 0, dockedHeight_ = 0;
};

// Prints the last ImGui item's rectangle under `key` (nothing for an empty key).
void printRect(const std::string& key);
// The same for a rectangle given (the panel window's: "panel").
void printRect(const std::string& key, float x, float y, float w, float h);

// The keys texel-view answers to, one "KEY  what" line each (the help window and --help).
const std::vector<std::pair<std::string, std::string>>& viewerKeys();

} // namespace texel
