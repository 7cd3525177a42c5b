#include "engine/scene/gltf_mesh.h"

#include "engine/core/error.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/model_images.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>

namespace texel {

namespace {

// pbrMetallicRoughness's factors as texel's Blinn-Phong keys (docs/scene.md, "glTF models"):
// the exponent of the Blinn-Phong lobe that matches a microfacet distribution of width
// alpha = roughness^2, n = 2 / alpha^2 - 2 (Walter et al. 2007, sec. 5.2, the Beckmann-Phong
// correspondence), in [1, 1024]; the specular weight the Fresnel reflectance at normal
// incidence, F0 = mix(0.04, the base colour's mean, metallic) (glTF 2.0 Appendix B's f0). The
// diffuse albedo stays the base colour: texel's forward lighting has no environment for a
// metal to reflect, so dropping a metal's diffuse term would leave it black but for its
// highlight.
void shadeMetallicRoughness(const GltfMaterial& g, Material& m) {
    const float alpha = std::max(g.roughness * g.roughness, 1e-3f);
    m.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 1024.0f);
    const glm::vec3 base(g.baseColorFactor);
    m.specular = glm::mix(0.04f, (base.r + base.g + base.b) / 3.0f, g.metallic);
}

std::string where(const GltfModel& model, int index, const char* what) {
    return model.path.string() + " material " + std::to_string(index) + " " + what;
}

// glTF's alpha, sides, occlusion and emission as the forward technique's parameters
// (passes/forward/forward_material.h); only what differs from forward's defaults is set, so a
// scene written back keeps what the file said and nothing else.
void forwardMaterial(const GltfModel& model, int index, Material& m) {
    const GltfMaterial defaults;
    const GltfMaterial& g = index >= 0 ? model.materials.at(size_t(index)) : defaults;
    auto set = [&](const char* key, ParamValue value, const char* what) {
        m.params.setRaw(key, std::move(value), where(model, index, what));
    };
    if (!g.doubleSided) set("double_sided", false, "doubleSided");
    if (g.alphaMode != GltfMaterial::Alpha::Opaque) {
        const bool mask = g.alphaMode == GltfMaterial::Alpha::Mask;
        set("alpha_mode", std::string(mask ? "mask" : "blend"), "alphaMode");
        if (mask && g.alphaCutoff != 0.5f)
            set("alpha_cutoff", double(g.alphaCutoff), "alphaCutoff");
        if (g.baseColorFactor.a != 1.0f)
            set("opacity", double(g.baseColorFactor.a), "baseColorFactor");
    }
    if (g.occlusionImage >= 0) {
        const GltfSampler& s = g.occlusionSampler;
        set("occlusion_map",
            modelImageName({model.path, g.occlusionImage, 1, s.wrapS, s.wrapT, s.filter}),
            "occlusionTexture");
        if (g.occlusionStrength != 1.0f)
            set("occlusion_strength", double(g.occlusionStrength), "occlusionTexture.strength");
    }
    if (g.emissiveFactor != glm::vec3(0.0f))
        set("emissive", NumberList{{g.emissiveFactor.r, g.emissiveFactor.g, g.emissiveFactor.b}, 1},
            "emissiveFactor");
    if (g.emissiveImage >= 0 && g.emissiveFactor != glm::vec3(0.0f)) {
        const GltfSampler& s = g.emissiveSampler;
        set("emissive_map",
            modelImageName({model.path, g.emissiveImage, 1, s.wrapS, s.wrapT, s.filter}),
            "emissiveTexture");
    }
}

} // namespace

Material gltfMaterial(const GltfModel& model, int index, const std::string& technique) {
    Material m;
    // glTF's default material (spec 3.9.1, 5.19): white, no texture, metallic 1, roughness 1.
    m.texture = "white";
    shadeMetallicRoughness(GltfMaterial{}, m);
    if (technique == "forward") forwardMaterial(model, index, m);
    if (index < 0) return m;
    const GltfMaterial& g = model.materials.at(size_t(index));
    m.color = glm::vec3(g.baseColorFactor); // alpha: forward's opacity
    shadeMetallicRoughness(g, m);
    // The mesh's uv is the base colour texture's set and transform (gltf_loader.h).
    if (g.baseColorImage >= 0)
        m.texture = modelImageName(
            {model.path, g.baseColorImage, 1, g.baseColorSampler.wrapS, g.baseColorSampler.wrapT});
    // Only the forward technique takes every filter name; the others sample trilinearly and
    // refuse anything else, so they keep the default.
    if (technique == "forward") m.filter = g.baseColorSampler.filter;
    // The normal technique's map (passes/normal): glTF's maps are OpenGL-convention, its
    // default normal_green; the scale is baked into the uploaded map, the sampler's wrap modes
    // ride in the name as the base colour's do.
    if (technique == "normal" && g.normalImage >= 0 && g.normalOnMeshUv)
        m.params.setRaw(
            "normal_map",
            modelImageName({model.path, g.normalImage, g.normalScale, g.normalSampler.wrapS,
                            g.normalSampler.wrapT, g.normalSampler.filter}),
            where(model, index, "normalTexture"));
    return m;
}

std::vector<MeshInstance>
expandGltfMesh(const MeshInstance& entry, std::shared_ptr<const GltfModel> model,
               const std::string& sceneTechnique,
               const std::function<Material(const Material&)>& overScene) {
    const Material sceneOnly = overScene(Material{});
    const std::string technique =
        sceneOnly.technique.empty() ? sceneTechnique : sceneOnly.technique;
    std::vector<MeshInstance> out;
    out.reserve(model->draws.size());
    for (size_t d = 0; d < model->draws.size(); ++d) {
        MeshInstance m = entry;
        m.model = model;
        m.modelDraw = int(d);
        m.material = overScene(gltfMaterial(*model, model->draws[d].material, technique));
        out.push_back(std::move(m));
    }
    return out;
}

Camera gltfCamera(const MeshInstance& entry, int index) {
    const GltfModel& model = *entry.model;
    const std::string file = model.path.filename().string();
    if (size_t(index) >= model.cameras.size())
        throw InputError(file + " has " + std::to_string(model.cameras.size()) +
                         " cameras, so no camera " + std::to_string(index));
    const GltfCamera& g = model.cameras[size_t(index)];
    if (!g.placed)
        throw InputError(file + ": no node of the drawn scene places camera " +
                         std::to_string(index));
    if (!g.perspective)
        throw InputError(file + ": camera " + std::to_string(index) +
                         " is orthographic; texel's cameras are perspective");
    if (!(g.yfov > 0 && g.yfov < glm::pi<float>()) || !(g.znear > 0) ||
        !(g.zfar == 0 || g.zfar > g.znear))
        throw InputError(file + ": camera " + std::to_string(index) +
                         " needs 0 < yfov < pi, znear > 0 and zfar > znear (or none)");
    // The entry's own transform without the draw's node: MeshInstance::transform() of the
    // entry with no model.
    MeshInstance placement = entry;
    placement.model = nullptr;
    const glm::mat4 world = placement.transform() * g.transform;
    Camera c;
    c.position = glm::vec3(world * glm::vec4(0, 0, 0, 1));
    const glm::vec3 forward = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    const glm::vec3 up = glm::vec3(world * glm::vec4(0, 1, 0, 0));
    if (!(glm::length(forward) > 1e-6f) || !(glm::length(glm::cross(forward, up)) > 1e-6f))
        throw InputError(file + ": camera " + std::to_string(index) +
                         "'s node transform collapses its view direction");
    c.target = c.position + glm::normalize(forward);
    c.up = glm::normalize(up);
    c.fov = glm::degrees(g.yfov);
    c.near = g.znear;
    // An infinite glTF projection: texel's is finite, 10^4 times the near plane out.
    c.far = g.zfar > 0 ? g.zfar : g.znear * 1e4f;
    c.gltf = index;
    return c;
}

} // namespace texel
