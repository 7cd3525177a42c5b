#include "tools/texel-view/viewer_panel.h"

#include "engine/scene/builtin_scenes.h"
#include "passes/technique.h"
#include "tools/texel-view/param_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>

namespace texel {
namespace {

constexpr size_t kHistory = 120; // frames in the frame-time graph
constexpr float kPanelWidth = 360;

std::string vec3Text(const float* v) {
    return "[" + numberText(v[0]) + "," + numberText(v[1]) + "," + numberText(v[2]) + "]";
}

std::string meshLabel(const Scene& scene, size_t i) {
    const MeshInstance& m = scene.meshes[i];
    return std::to_string(i) + ": " + (m.shape.empty() ? m.file.filename().string() : m.shape);
}

// A slider over a value the scene loader bounds more loosely; the loader still judges it.
void numberSlider(const char* label, float value, float min, float max, const std::string& key,
                  std::vector<std::string>& changes, ImGuiSliderFlags flags = 0) {
    if (ImGui::SliderFloat(label, &value, min, max, "%.3g", flags))
        changes.push_back(key + "=" + numberText(value));
}

} // namespace

const std::vector<std::pair<std::string, std::string>>& viewerKeys() {
    static const std::vector<std::pair<std::string, std::string>> keys = {
        {"left drag", "orbit the camera around its target (360 degrees across the window's width)"},
        {"right drag", "pan (also shift + left drag): the scene follows the cursor"},
        {"wheel", "move closer / away (a step: 0.9x or 1/0.9x the distance)"},
        {"R", "reset the camera to the scene's"},
        {"Tab", "the selected mesh's next technique that takes it"},
        {"1 .. 9", "the selected mesh's technique by number (texel-render --list's order)"},
        {"T", "every mesh's next technique"},
        {"A", "raise every material's ambient by 0.1"},
        {"P / F12", "screenshot PNG next to the scene (name printed)"},
        {"C", "print the camera as TOML"},
        {"Space", "pause / resume (the last frame stays on screen)"},
        {"N", "render one frame while paused"},
        {"V", "vsync on / off (FIFO / mailbox or immediate, as the surface offers)"},
        {"G", "debug view: final picture, HDR target, depth"},
        {"F2", "show / hide the panel"},
        {"H / F1", "show / hide this list"},
        {"Esc", "quit"},
    };
    return keys;
}

DrawCounts drawCounts(const GpuScene& scene) {
    DrawCounts counts;
    for (const GpuDraw& draw : scene.draws()) {
        ++counts.draws;
        if (draw.mesh) counts.triangles += draw.mesh->indexCount / 3;
    }
    return counts;
}

void ViewerPanel::addFrame(double frameMs, std::vector<PassTiming> passes) {
    frameMs_.push_back(float(frameMs));
    if (frameMs_.size() > kHistory) frameMs_.pop_front();
    if (!passes.empty()) passes_ = std::move(passes);
}

std::string ViewerPanel::layoutKey(const std::string& key) {
    if (!printWidgets || !printed_.insert(key).second) return {};
    return key;
}

void printRect(const std::string& key) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    printRect(key, a.x, a.y, b.x - a.x, b.y - a.y);
}

void printRect(const std::string& key, float x, float y, float w, float h) {
    if (key.empty()) return;
    std::printf("texel-view: widget %s %d %d %d %d\n", key.c_str(), int(x), int(y), int(w), int(h));
    std::fflush(stdout);
}

double ViewerPanel::meanFrameMs(size_t frames) const {
    const size_t n = std::min(frames, frameMs_.size());
    double sum = 0;
    for (size_t i = frameMs_.size() - n; i < frameMs_.size(); ++i)
        sum += frameMs_[i];
    return n ? sum / double(n) : 0.0;
}

std::optional<VkRect2D> ViewerPanel::visibleArea(VkExtent2D extent, float scaleX,
                                                 float scaleY) const {
    if (!cover_) return std::nullopt;
    return uncoveredArea(CoverRect{cover_->x0 * scaleX, cover_->y0 * scaleY, cover_->x1 * scaleX,
                                   cover_->y1 * scaleY},
                         extent);
}

void ViewerPanel::printVisible(const std::optional<VkRect2D>& visible) {
    if (!printWidgets) return;
    const std::string line = visible ? "drawn in " + std::to_string(visible->offset.x) + " " +
                                           std::to_string(visible->offset.y) + " " +
                                           std::to_string(visible->extent.width) + " " +
                                           std::to_string(visible->extent.height)
                                     : std::string("drawn whole");
    if (visiblePrinted_ == line) return;
    visiblePrinted_ = line;
    std::printf("texel-view: frame %s\n", line.c_str());
    std::fflush(stdout);
}

PanelEdits ViewerPanel::draw(const Scene& scene) {
    PanelEdits edits;
    cover_.reset();
    // The key list is drawn after the panel: made later, it is in front of it (H pressed at
    // the start had it behind the panel).
    if (!visible) {
        if (help) helpWindow();
        return edits;
    }
    // Docked to the window's left edge, its whole height, and opaque: the frame then draws only
    // the part beside it (panel_cover.h). While it stays docked it follows the window's height.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, display.y), ImGuiCond_FirstUseEver);
    if (docked_ && display.y != dockedHeight_) {
        ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(dockedWidth_, display.y), ImGuiCond_Always);
    }
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    const bool open = ImGui::Begin("texel");
    ImGui::PopStyleVar();
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    docked_ = !ImGui::IsWindowCollapsed() && pos.x <= 0 && pos.y <= 0 && size.y >= display.y;
    dockedWidth_ = size.x;
    dockedHeight_ = display.y;
    if (!ImGui::IsWindowCollapsed())
        cover_ = CoverRect{pos.x, pos.y, pos.x + size.x, pos.y + size.y};
    printRect(layoutKey("panel"), pos.x, pos.y, size.x, size.y);
    if (open) {
        ImGui::PushItemWidth(170);
        if (!shaderError_.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 90, 255));
            ImGui::TextWrapped("%s (the previous pipelines keep rendering)", shaderError_.c_str());
            ImGui::PopStyleColor();
            printRect(layoutKey("shader error"));
        }
        if (!error_.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 90, 255));
            ImGui::TextWrapped("%s", error_.c_str());
            ImGui::PopStyleColor();
            printRect(layoutKey("error"));
        }
        if (ImGui::CollapsingHeader("Mesh", ImGuiTreeNodeFlags_DefaultOpen))
            meshSection(scene, edits);
        const bool sceneOpen = ImGui::CollapsingHeader("Scene");
        printRect(layoutKey("Scene header"));
        if (sceneOpen) sceneSection(scene, edits);
        debugViewSection();
        if (ImGui::CollapsingHeader("Timings", ImGuiTreeNodeFlags_DefaultOpen))
            timingSection(scene);
        ImGui::PopItemWidth();
    }
    ImGui::End();
    if (help) helpWindow();
    return edits;
}

void ViewerPanel::meshSection(const Scene& scene, PanelEdits& edits) {
    std::vector<std::string>& changes = edits.changes;
    if (scene.meshes.empty()) return;
    selectedMesh = std::min<uint32_t>(selectedMesh, uint32_t(scene.meshes.size() - 1));
    if (ImGui::BeginCombo("mesh", meshLabel(scene, selectedMesh).c_str())) {
        for (size_t i = 0; i < scene.meshes.size(); ++i)
            if (ImGui::Selectable(meshLabel(scene, i).c_str(), i == selectedMesh))
                selectedMesh = uint32_t(i);
        ImGui::EndCombo();
    }
    const Material& material = scene.meshes[selectedMesh].material;
    const std::string prefix = "mesh." + std::to_string(selectedMesh) + ".material.";
    if (ImGui::BeginCombo("technique", material.technique.c_str())) {
        for (const TechniqueInfo& t : techniques()) {
            const bool current = t.name == material.technique;
            if (ImGui::Selectable(t.name.c_str(), current) && !current) edits.technique = t.name;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.description.c_str());
        }
        ImGui::EndCombo();
    }
    // The technique's own parameters, from its declaration.
    const TechniqueInfo& technique = findTechnique(material.technique);
    for (const ParamDecl& decl : technique.params) {
        const std::string key = prefix + decl.name;
        const std::string value =
            paramWidget(decl, technique.params, material.params, layoutKey(key));
        if (!value.empty()) changes.push_back(key + "=" + value);
    }
    // Keys every surface technique shares (engine/scene's, not a technique's declaration).
    ImGui::Separator();
    if (ImGui::BeginCombo("filter", material.filter.c_str())) {
        for (const std::string& f : textureFilterNames())
            if (ImGui::Selectable(f.c_str(), f == material.filter) && f != material.filter)
                changes.push_back(prefix + "filter=\"" + f + "\"");
        ImGui::EndCombo();
    }
    printRect(layoutKey(prefix + "filter"));
    if (ImGui::BeginCombo("mapping", nameOf(material.mapping).c_str())) {
        for (const std::string& m : mappingNames())
            if (ImGui::Selectable(m.c_str(), m == nameOf(material.mapping)) &&
                m != nameOf(material.mapping))
                changes.push_back(prefix + "mapping=\"" + m + "\"");
        ImGui::EndCombo();
    }
    // The built-in function textures; an image file or a baked texture is shown, not offered.
    const std::string texture = material.texture.substr(material.texture.rfind('/') + 1);
    if (ImGui::BeginCombo("texture", texture.c_str())) {
        for (const std::string& t : builtinTextureNames())
            if (ImGui::Selectable(t.c_str(), t == material.texture) && t != material.texture)
                changes.push_back(prefix + "texture=\"" + t + "\"");
        ImGui::EndCombo();
    }
    float color[3] = {material.color.r, material.color.g, material.color.b};
    if (ImGui::ColorEdit3("color", color)) changes.push_back(prefix + "color=" + vec3Text(color));
    printRect(layoutKey(prefix + "color"));
    numberSlider("ambient", material.ambient, 0, 1, prefix + "ambient", changes);
    numberSlider("specular", material.specular, 0, 1, prefix + "specular", changes);
}

void ViewerPanel::sceneSection(const Scene& scene, PanelEdits& edits) {
    std::vector<std::string>& changes = edits.changes;
    const std::string shown = scene.file.empty() ? scene.name : scene.file.filename().string();
    if (ImGui::BeginCombo("scene", shown.c_str())) {
        for (const std::string& name : builtinSceneNames())
            if (ImGui::Selectable(name.c_str(), scene.file.empty() && name == scene.name))
                edits.scene = name;
        ImGui::EndCombo();
    }
    printRect(layoutKey("scene"));
    if (!scene.file.empty()) {
        ImGui::SameLine();
        if (ImGui::Button("reload")) edits.reload = true;
        printRect(layoutKey("reload"));
    }
    numberSlider("exposure", scene.output.exposure, 0.05f, 8.0f, "output.exposure", changes,
                 ImGuiSliderFlags_Logarithmic);
    printRect(layoutKey("output.exposure"));
    numberSlider("camera fov", scene.camera.fov, 10, 120, "camera.fov", changes);
    printRect(layoutKey("camera.fov"));
    if (ImGui::Button("reset camera (R)")) resetCamera_ = true;
    printRect(layoutKey("reset camera"));
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const std::string key = "light." + std::to_string(i) + ".";
        ImGui::PushID(int(i));
        ImGui::Text("light %zu (%s)", i,
                    light.type == Light::Type::Directional ? "directional" : "point");
        // Where it comes from: a directional light's travel direction (not zero: the loader
        // refuses it), a point light's position.
        const bool point = light.type == Light::Type::Point;
        const glm::vec3& where = point ? light.position : light.direction;
        float xyz[3] = {where.x, where.y, where.z};
        if (ImGui::DragFloat3(point ? "position" : "direction", xyz, 0.01f))
            changes.push_back(key + (point ? "position=" : "direction=") + vec3Text(xyz));
        printRect(layoutKey(key + (point ? "position" : "direction")));
        numberSlider("intensity", light.intensity, 0, 10, key + "intensity", changes);
        float color[3] = {light.color.r, light.color.g, light.color.b};
        if (ImGui::ColorEdit3("colour", color)) changes.push_back(key + "color=" + vec3Text(color));
        bool shadow = light.shadow;
        if (ImGui::Checkbox("shadow", &shadow))
            changes.push_back(key + "shadow=" + (shadow ? "true" : "false"));
        printRect(layoutKey(key + "shadow"));
        ImGui::PopID();
    }
}

void ViewerPanel::timingSection(const Scene& scene) {
    if (!frameMs_.empty()) {
        const float last = frameMs_.back();
        float mean = 0;
        for (float ms : frameMs_)
            mean += ms;
        mean /= float(frameMs_.size());
        ImGui::Text("frame %.1f ms (%.0f fps), mean of %zu: %.1f ms", last,
                    last > 0 ? 1000.0f / last : 0.0f, frameMs_.size(), mean);
        std::vector<float> history(frameMs_.begin(), frameMs_.end());
        ImGui::PlotLines("##frames", history.data(), int(history.size()), 0, nullptr, 0.0f,
                         FLT_MAX, ImVec2(300, 40));
        printRect(layoutKey("frame-time graph"));
    }
    ImGui::Text("%zu meshes, %zu lights, present mode %s (V)", scene.meshes.size(),
                scene.lights.size(), presentMode.c_str());
    ImGui::Text("%u draws, %llu triangles in the main view", counts.draws,
                (unsigned long long)counts.triangles);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the draws' index counts / 3, as recorded; shadow maps draw the casters "
                          "again, and tessellation and shells make triangles of their own");
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
    double total = 0;
    bool approximate = false;
    for (const PassTiming& t : passes_) {
        ImGui::Text("%s%7.2f ms  %s", t.approximate ? "~" : " ", t.ms, t.name.c_str());
        total += t.ms;
        approximate = approximate || t.approximate;
    }
    if (!passes_.empty()) {
        ImGui::Text(" %7.2f ms  GPU total", total);
        if (approximate)
            ImGui::TextWrapped("~ approximate: lavapipe bins draws and rasterizes later, so a "
                               "graphics pass's timestamps misattribute time between passes");
    }
}

// The debug view's picker: the frame's window-sized images, every shadow-map layer, every draw's
// images (a mip level chosen below) and SATs.
void ViewerPanel::debugViewSection() {
    std::vector<std::pair<std::string, DebugSource>> items;
    for (DebugView v : {DebugView::Final, DebugView::Hdr, DebugView::Depth})
        items.push_back({debugViewNames()[size_t(v)], DebugSource{v}});
    for (uint32_t l = 0; l < catalog.shadowLayers; ++l) {
        DebugSource s{DebugView::Shadow};
        s.layer = l;
        items.push_back({"shadow map layer " + std::to_string(l), s});
    }
    for (const DebugImageEntry& e : catalog.images) {
        DebugSource s{DebugView::Image};
        s.draw = e.draw, s.image = e.image;
        s.level = debug.view == DebugView::Image && debug.draw == e.draw && debug.image == e.image
                      ? debug.level
                      : 0;
        items.push_back({"draw " + std::to_string(e.draw) + " " + e.image + " (" +
                             std::to_string(e.width) + "x" + std::to_string(e.height) + ", " +
                             std::to_string(e.levels) + " mips)",
                         s});
    }
    for (uint32_t d : catalog.satDraws) {
        DebugSource s{DebugView::Sat};
        s.draw = d;
        items.push_back({"draw " + std::to_string(d) + " SAT (normalized)", s});
    }
    std::string current = describe(debug);
    for (const auto& [label, s] : items)
        if (s == debug) current = label;
    if (ImGui::BeginCombo("view (G)", current.c_str())) {
        for (const auto& [label, s] : items)
            if (ImGui::Selectable(label.c_str(), s == debug)) {
                debug = s;
                std::printf("texel-view: view %s\n", describe(debug).c_str());
                std::fflush(stdout);
            }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("a graph image in place of the final picture: hdr, the linear "
                          "radiance clamped (no exposure; a scene drawn directly into the "
                          "display has none and shows its final picture); depth, linearized, "
                          "log scale from near (white) to far (black); a shadow-map layer, a "
                          "texture's mip level or a SAT, fitted to the window from the top left, "
                          "as stored (a pixel's byte is 255 x the value)");
    if (debug.view == DebugView::Image)
        for (const DebugImageEntry& e : catalog.images)
            if (e.draw == debug.draw && e.image == debug.image && e.levels > 1) {
                int level = int(debug.level);
                if (ImGui::SliderInt("mip level", &level, 0, int(e.levels) - 1)) {
                    debug.level = uint32_t(level);
                    std::printf("texel-view: view %s\n", describe(debug).c_str());
                    std::fflush(stdout);
                }
            }
}

void ViewerPanel::helpWindow() {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::SetNextWindowPos(ImVec2(size.x - 8, 8), ImGuiCond_Always, ImVec2(1, 0));
    // Never wider or taller than the window: in a small one the descriptions wrap (and the list
    // scrolls), where they used to run off both sides of it.
    ImGui::SetNextWindowSizeConstraints(
        ImVec2(0, 0), ImVec2(std::max(size.x - 16, 1.0f), std::max(size.y - 16, 1.0f)));
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("keys", &help, ImGuiWindowFlags_AlwaysAutoResize)) {
        float keyWidth = 0;
        for (const auto& [key, what] : viewerKeys())
            keyWidth = std::max(keyWidth, ImGui::CalcTextSize(key.c_str()).x);
        const float column = style.WindowPadding.x + keyWidth + style.ItemSpacing.x;
        // Wrapped at the widest the window may be (window-local x, a scrollbar's room kept for
        // a list taller than the window), not before.
        const float wrapAt =
            std::max(size.x - 16 - style.WindowPadding.x - style.ScrollbarSize, column + 60);
        for (const auto& [key, what] : viewerKeys()) {
            ImGui::TextUnformatted(key.c_str());
            ImGui::SameLine(column);
            ImGui::PushTextWrapPos(wrapAt);
            ImGui::TextWrapped("%s", what.c_str());
            ImGui::PopTextWrapPos();
        }
        // Once it has its size (an auto-sized window is measured in its first frame).
        if (!ImGui::IsWindowAppearing()) {
            if (const std::string key = layoutKey("keys window"); !key.empty()) {
                const ImVec2 at = ImGui::GetWindowPos(), extent = ImGui::GetWindowSize();
                std::printf("texel-view: widget %s %d %d %d %d\n", key.c_str(), int(at.x),
                            int(at.y), int(extent.x), int(extent.y));
                std::fflush(stdout);
            }
        }
    }
    ImGui::End();
}

} // namespace texel
