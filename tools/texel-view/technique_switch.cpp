#include "tools/texel-view/technique_switch.h"

#include "engine/core/error.h"

#include <algorithm>

namespace texel {
namespace {

Scene switched(const FrameRenderer& renderer, std::optional<uint32_t> mesh,
               const std::string& technique, bool keepShared) {
    Scene scene = renderer.gpuScene().scene();
    scene.camera = renderer.camera();
    const std::vector<ParamDecl>& decls = findTechnique(technique).params;
    for (uint32_t i = 0; i < scene.meshes.size(); ++i) {
        if (mesh && *mesh != i) continue;
        Material& m = scene.meshes[i].material;
        TechniqueParams kept;
        for (const auto& [name, value] : m.params.values()) {
            const bool declared = std::any_of(decls.begin(), decls.end(),
                                              [&](const ParamDecl& d) { return d.name == name; });
            if (keepShared && declared && m.params.given(name))
                kept.setRaw(name, value, "texel-view (kept from " + m.technique + ")");
        }
        m.params = std::move(kept);
        m.technique = technique;
        m.techniqueFromScene = false;
    }
    return scene;
}

} // namespace

ChangeResult switchTechnique(FrameRenderer& renderer, std::optional<uint32_t> mesh,
                             const std::string& technique) {
    try {
        return renderer.applyScene(switched(renderer, mesh, technique, true));
    } catch (const InputError&) {
        // The kept parameters in a mode the new technique does not read them in: its defaults.
        return renderer.applyScene(switched(renderer, mesh, technique, false));
    }
}

} // namespace texel
