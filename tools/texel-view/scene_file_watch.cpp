#include "tools/texel-view/scene_file_watch.h"

#include "engine/core/error.h"
#include "engine/scene/scene_loader.h"
#include "passes/technique.h"
#include "tools/texel-view/viewer_panel.h"

#include <cstdio>
#include <system_error>

namespace texel {
namespace {

bool sameCamera(const Camera& a, const Camera& b) {
    return a.position == b.position && a.target == b.target && a.up == b.up && a.fov == b.fov &&
           a.near == b.near && a.far == b.far;
}

} // namespace

SceneFileWatch::SceneFileWatch(const Scene& scene, std::vector<std::string> overrides)
    : file_(scene.file), overrides_(std::move(overrides)), fileCamera_(scene.camera) {
    if (!file_.empty()) last_ = stamp();
}

std::optional<SceneFileWatch::Stamp> SceneFileWatch::stamp() const {
    std::error_code ec;
    Stamp s{std::filesystem::last_write_time(file_, ec), 0};
    if (ec) return std::nullopt;
    s.size = std::filesystem::file_size(file_, ec);
    if (ec) return std::nullopt;
    return s;
}

std::optional<Scene> SceneFileWatch::changed(ViewerPanel& panel, const Camera& shown, bool now) {
    if (file_.empty()) return std::nullopt;
    const auto clock = std::chrono::steady_clock::now();
    if (!now && clock < nextPoll_) return std::nullopt;
    nextPoll_ = clock + std::chrono::milliseconds(500);
    const std::optional<Stamp> s = stamp();
    if (!s || (last_ && *s == *last_)) return std::nullopt; // unchanged, or gone while saved
    last_ = s;
    try {
        Scene scene = loadScene(file_.string(), overrides_);
        checkTechniques(scene);
        const bool cameraEdited = !sameCamera(scene.camera, fileCamera_);
        fileCamera_ = scene.camera;
        if (!cameraEdited) scene.camera = shown;
        return scene;
    } catch (const InputError& e) {
        const std::string line = printable(e.what());
        std::fprintf(stderr, "texel-view: reload: %s\n", line.c_str());
        panel.setResult("reload: " + line);
        return std::nullopt;
    }
}

} // namespace texel
