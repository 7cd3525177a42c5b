#include "engine/scene/gltf_mesh.h"

#include "engine/core/error.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/model_images.h"

#include <glm/gtc/constants.hpp>

namespace texel {

Material gltfMaterial(const GltfModel& model, int index, const std::string& technique) {
    Material m;
    // glTF's default material (spec 3.9.1): white, no texture.
    m.texture = "white";
    if (index < 0) return m;
    const GltfMaterial& g = model.materials.at(size_t(index));
    m.color = glm::vec3(g.baseColorFactor); // alpha: alpha modes are not drawn yet
    // The mesh's uv is the base colour texture's set and transform (gltf_loader.h).
    if (g.baseColorImage >= 0)
        m.texture = modelImageName(
            {model.path, g.baseColorImage, 1, g.baseColorSampler.wrapS, g.baseColorSampler.wrapT});
    // Only the forward technique takes every filter name; the others sample trilinearly and
    // refuse anything else, so they keep the default.
    if (technique == "forward") m.filter = g.baseColorSampler.filter;
    // The normal technique's map (passes/normal): glTF's maps are OpenGL-convention, its
    // default normal_green; the scale is baked into the uploaded map.
    if (technique == "normal" && g.normalImage >= 0 && g.normalOnMeshUv)
        m.params.setRaw("normal_map", modelImageName({model.path, g.normalImage, g.normalScale}),
                        model.path.string() + " material " + std::to_string(index) +
                            " normalTexture");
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
