#include "tools/texel-view/hot_reload.h"

#include "engine/core/error.h"
#include "tools/texel-view/viewer_keys.h"

#include <chrono>
#include <cstdio>

namespace texel {

bool reloadSceneFile(ViewerSession& s, bool now) {
    std::optional<Scene> next = s.watch.changed(s.panel, s.renderer->camera(), now);
    if (!next) return false;
    try {
        printChange("reload " + next->file.string(), s.renderer->applyScene(*next));
        s.panel.setStatus("reloaded " + next->file.filename().string());
        s.panel.setResult({}); // a broken edit's error before it (or a refused change's) is over
    } catch (const InputError&) {
        const std::string error = s.replaceRenderer(*next);
        std::printf("texel-view: reload %s: %s\n", next->file.string().c_str(),
                    error.empty() ? "a new renderer (the meshes changed)" : error.c_str());
        s.panel.setStatus(
            error.empty() ? "reloaded " + next->file.filename().string() + " (new renderer)" : "");
        s.panel.setResult(error);
    }
    return true;
}

void reloadShaders(ViewerSession& s, uint32_t frame, bool now) {
    if (!s.shaderReload) return;
    ShaderReload& reload = *s.shaderReload;
    switch (reload.poll(now)) {
    case ShaderReload::Outcome::None:
        break;
    case ShaderReload::Outcome::Failed:
        if (reload.error() != s.panel.shaderError()) {
            std::fprintf(stderr, "texel-view: %s (the previous pipelines keep rendering)\n",
                         printable(reload.error()).c_str());
            std::fflush(stderr);
        }
        s.panel.setShaderError(reload.error());
        break;
    case ShaderReload::Outcome::Reloaded: {
        const auto t0 = std::chrono::steady_clock::now();
        const std::string error = s.remakePipelines();
        if (!error.empty()) {
            reload.revert(error);
            std::fprintf(stderr,
                         "texel-view: shader reload: %s (the previous pipelines keep "
                         "rendering)\n",
                         error.c_str());
        }
        const Camera shown = s.input.orbit.camera();
        s.panel.setShaderError(error);
        std::string names;
        for (const std::string& n : reload.reloaded())
            names += (names.empty() ? "" : ", ") + n;
        std::printf("texel-view: frame %u: shaders reloaded (%s): %s, %.0f ms\n", frame,
                    names.c_str(), error.empty() ? "pipelines made again" : error.c_str(),
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count());
        std::fflush(stdout);
        s.renderer->setCamera(shown);
        break;
    }
    }
}

} // namespace texel
