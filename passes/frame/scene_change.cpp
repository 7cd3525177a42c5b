#include "passes/frame/scene_change.h"

#include "engine/core/error.h"
#include "engine/scene/solid_texture.h"
#include "engine/scene/scene_write.h"
#include "passes/technique.h"

#include <algorithm>

namespace texel {
namespace {

// The material keys every technique shares, by what a change of them costs. Constants and
// mapping uniforms are written in place (GpuScene::updateMeshes); mapping, inverse, seam,
// filter and shininess (a whole exponent is lighting.glsl's TEXEL_SHININESS: MaterialKey) are
// specialization constants; a texture may be a new upload.
ChangeKind sharedMaterialKey(const std::string& key) {
    static const std::vector<std::string> values = {"color",
                                                    "ambient",
                                                    "specular",
                                                    "uv_scale",
                                                    "uv_rotate",
                                                    "projection_axis",
                                                    "projection_center",
                                                    "projection_scale",
                                                    "triplanar_sharpness",
                                                    "solid_translate",
                                                    "solid_rotate",
                                                    "solid_scale"};
    if (std::find(values.begin(), values.end(), key) != values.end()) return ChangeKind::Value;
    if (key == "texture") return ChangeKind::Image;
    if (key == "technique") return ChangeKind::Technique;
    return ChangeKind::Pipeline; // mapping, inverse, seam, filter, shininess
}

ChangeKind paramKind(const std::string& technique, const std::string& key) {
    std::vector<ParamDecl> decls = findTechnique(technique).params;
    decls.insert(decls.end(), solidTextureParams().begin(), solidTextureParams().end());
    for (const ParamDecl& d : decls)
        if (d.name == key)
            return d.change == ParamChange::Value      ? ChangeKind::Value
                   : d.change == ParamChange::Pipeline ? ChangeKind::Pipeline
                                                       : ChangeKind::Image;
    return sharedMaterialKey(key);
}

toml::table lightTable(const Light& l) {
    Scene one;
    one.lights = {l};
    return *sceneToToml(one)["light"][0].as_table();
}

bool sameCamera(const Camera& a, const Camera& b) {
    return a.position == b.position && a.target == b.target && a.up == b.up && a.fov == b.fov &&
           a.near == b.near && a.far == b.far;
}

} // namespace

const char* changeKindName(ChangeKind kind) {
    switch (kind) {
    case ChangeKind::None:
        return "none";
    case ChangeKind::Value:
        return "value";
    case ChangeKind::Pipeline:
        return "pipeline";
    case ChangeKind::Image:
        return "image";
    case ChangeKind::Technique:
        return "technique";
    }
    return "?";
}

SceneChangePlan planSceneChange(const Scene& before, const Scene& after) {
    SceneChangePlan plan;
    auto note = [&](ChangeKind kind, std::string key) {
        plan.kind = std::max(plan.kind, kind);
        plan.keys.push_back(std::move(key));
    };
    const toml::table a = sceneToToml(before), b = sceneToToml(after);
    if (after.meshes.size() != before.meshes.size())
        throw InputError("the number of meshes cannot change while rendering (" +
                         std::to_string(before.meshes.size()) + " -> " +
                         std::to_string(after.meshes.size()) + "; restart with --set)");
    if (a["decal"] != b["decal"])
        throw InputError("decals cannot change while rendering (restart with --set)");
    if (a["environment"] != b["environment"])
        throw InputError("the environment cannot change while rendering yet (restart with --set)");
    if (!sameCamera(before.camera, after.camera)) {
        plan.camera = true;
        note(ChangeKind::Value, "camera");
    }
    if (a["light"] != b["light"]) {
        plan.lights = true;
        note(ChangeKind::Value, "light");
        plan.shadows = before.lights.size() != after.lights.size();
        for (size_t i = 0; i < before.lights.size() && !plan.shadows; ++i) {
            Light l = after.lights[i];
            l.color = before.lights[i].color;
            l.intensity = before.lights[i].intensity;
            plan.shadows = lightTable(l) != lightTable(before.lights[i]);
        }
    }
    if (a["output"] != b["output"]) {
        plan.output = true;
        note(ChangeKind::Value, "output");
    }
    for (size_t i = 0; i < before.meshes.size(); ++i) {
        const MeshInstance &m0 = before.meshes[i], &m1 = after.meshes[i];
        const std::string mesh = "mesh." + std::to_string(i);
        if (m0.shape != m1.shape || m0.file != m1.file)
            throw InputError("'" + mesh +
                             "' cannot change its shape or file while rendering "
                             "(restart with --set)");
        bool changed = false;
        if (m0.translate != m1.translate || m0.rotate != m1.rotate || m0.scale != m1.scale) {
            plan.transforms = changed = true;
            note(ChangeKind::Value, mesh + ".transform");
        }
        const toml::table t0 = materialToToml(m0.material, true),
                          t1 = materialToToml(m1.material, true);
        if (m0.material.technique != m1.material.technique) {
            plan.techniqueMoves.push_back(uint32_t(i));
            changed = true;
            note(ChangeKind::Technique, mesh + ".material.technique");
        } else {
            for (const auto& [key, value] : t1) {
                using View = toml::node_view<const toml::node>;
                if (View(t0.get(key)) == View(&value)) continue;
                changed = true;
                ChangeKind kind = paramKind(m1.material.technique, std::string(key.str()));
                // Into or out of anisotropic, an image texture is stored anew (linear RGBA16F
                // for anisotropic: engine/render/color_texture_storage.h).
                if (key.str() == "filter" &&
                    (m0.material.filter == "anisotropic") !=
                        (m1.material.filter == "anisotropic") &&
                    !isFunctionTexture(m1.material.texture) && !isSolidTexture(m1.material.texture))
                    kind = ChangeKind::Image;
                note(kind, mesh + ".material." + std::string(key.str()));
            }
        }
        if (changed) plan.meshes.push_back(uint32_t(i));
    }
    return plan;
}

} // namespace texel
