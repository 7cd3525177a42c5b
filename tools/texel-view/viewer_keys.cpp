#include "tools/texel-view/viewer_keys.h"

#include "engine/core/error.h"
#include "tools/texel-view/technique_switch.h"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <fstream>

#include <unistd.h>

namespace texel {
namespace {

// The next technique after `current` (texel-render --list's order) that takes the meshes.
void nextTechnique(FrameRenderer& renderer, const std::string& who, std::optional<uint32_t> mesh,
                   std::string current);

// "[camera] ..." as a scene file writes it, for pasting a view into one.
void printCamera(const Camera& c);

} // namespace

void printChange(const std::string& what, const ChangeResult& r) {
    std::printf("texel-view: %s: %s change, %llu pipelines created, %u upload graphs, %.2f ms\n",
                what.c_str(), changeKindName(r.plan.kind),
                (unsigned long long)r.pipelinesCreated, r.uploadGraphs, r.milliseconds);
    std::fflush(stdout);
}

std::string joined(const std::vector<std::string>& changes) {
    std::string text;
    for (const std::string& c : changes)
        text += (text.empty() ? "" : " ") + c;
    return text;
}

// A change from a key or the panel: applied, or its one line printed (and returned) and nothing
// changed. Only a --script change ends the program when refused.
std::string tryApply(FrameRenderer& renderer, const std::string& who,
                     const std::vector<std::string>& changes) {
    try {
        printChange(who + ": " + joined(changes), renderer.apply(changes));
        return {};
    } catch (const InputError& e) {
        const std::string line = printable(e.what());
        std::fprintf(stderr, "texel-view: %s: %s\n", who.c_str(), line.c_str());
        return line;
    }
}

// A technique switch from a key or the panel (technique_switch.h): applied, or its one line
// printed (and returned) and nothing changed.
std::string trySwitch(FrameRenderer& renderer, const std::string& who,
                      std::optional<uint32_t> mesh, const std::string& technique) {
    const std::string what =
        (mesh ? "mesh." + std::to_string(*mesh) + ".material." : std::string("material.")) +
        "technique=" + technique;
    try {
        printChange(who + ": " + what, switchTechnique(renderer, mesh, technique));
        return {};
    } catch (const InputError& e) {
        const std::string line = printable(e.what());
        std::fprintf(stderr, "texel-view: %s: %s: %s\n", who.c_str(), what.c_str(), line.c_str());
        return what + ": " + line;
    }
}


// This process's resident set (/proc/self/statm's second field, in pages).
uint64_t residentKilobytes() {
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * uint64_t(sysconf(_SC_PAGESIZE)) / 1024;
}


// PATH/NAME-shot-N.png beside the scene file (the working folder for a built-in scene), the
// first N not taken.
std::filesystem::path nextScreenshotPath(const Scene& scene) {
    const std::filesystem::path dir =
        scene.file.empty() ? std::filesystem::current_path() : scene.file.parent_path();
    for (int n = 1;; ++n) {
        std::filesystem::path p = dir / (scene.name + "-shot-" + std::to_string(n) + ".png");
        if (!std::filesystem::exists(p)) return p;
    }
}


KeyEffects handleKey(FrameRenderer& renderer, ViewerPanel& panel, GLFWwindow* window, int key,
                     const Camera& shown) {
    KeyEffects effects;
    const Scene& scene = renderer.gpuScene().scene();
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    case GLFW_KEY_H:
    case GLFW_KEY_F1: panel.help = !panel.help; break;
    case GLFW_KEY_F2: panel.visible = !panel.visible; break;
    case GLFW_KEY_R: effects.resetCamera = true; break;
    case GLFW_KEY_SPACE: effects.togglePause = true; break;
    case GLFW_KEY_N: effects.step = true; break;
    case GLFW_KEY_V: effects.toggleVsync = true; break;
    case GLFW_KEY_G:
        // final -> hdr -> depth -> final; the panel's list has the other images.
        panel.debug = DebugSource{panel.debug.view == DebugView::Final  ? DebugView::Hdr
                                  : panel.debug.view == DebugView::Hdr ? DebugView::Depth
                                                                       : DebugView::Final};
        std::printf("texel-view: view %s\n", describe(panel.debug).c_str());
        std::fflush(stdout);
        break;
    case GLFW_KEY_C: printCamera(shown); break;
    case GLFW_KEY_P:
    case GLFW_KEY_F12: effects.screenshot = true; break;
    case GLFW_KEY_A: {
        // Every material's ambient + 0.1, back to 0 past 1.
        if (scene.meshes.empty()) break;
        const float a = scene.meshes[0].material.ambient;
        const float ambient = a + 0.1f > 1.0001f ? 0.0f : a + 0.1f;
        tryApply(renderer, "A", {"material.ambient=" + std::to_string(ambient)});
        break;
    }
    case GLFW_KEY_T:
        if (!scene.meshes.empty())
            nextTechnique(renderer, "T", std::nullopt, scene.meshes[0].material.technique);
        break;
    case GLFW_KEY_TAB:
        if (panel.selectedMesh < scene.meshes.size())
            nextTechnique(renderer, "Tab", panel.selectedMesh,
                          scene.meshes[panel.selectedMesh].material.technique);
        break;
    default:
        if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && size_t(key - GLFW_KEY_1) < techniques().size())
            panel.setResult(trySwitch(renderer, std::to_string(key - GLFW_KEY_0),
                                      panel.selectedMesh,
                                      techniques()[size_t(key - GLFW_KEY_1)].name));
    }
    return effects;
}

namespace {

void nextTechnique(FrameRenderer& renderer, const std::string& who, std::optional<uint32_t> mesh,
                   std::string current) {
    const std::vector<TechniqueInfo>& list = techniques();
    size_t at = 0;
    while (at < list.size() && list[at].name != current)
        ++at;
    for (size_t step = 1; step < list.size(); ++step)
        if (trySwitch(renderer, who, mesh, list[(at + step) % list.size()].name).empty()) return;
}

void printCamera(const Camera& c) {
    // %.9g: a float read back from the text is the same float, so a pasted view is this one.
    std::printf("[camera]\nposition = [%.9g, %.9g, %.9g]\ntarget = [%.9g, %.9g, %.9g]\n"
                "up = [%.9g, %.9g, %.9g]\nfov = %.9g\nnear = %.9g\nfar = %.9g\n",
                c.position.x, c.position.y, c.position.z, c.target.x, c.target.y, c.target.z,
                c.up.x, c.up.y, c.up.z, c.fov, c.near, c.far);
    std::fflush(stdout);
}

} // namespace

} // namespace texel
