#include "engine/scene/gltf_mesh.h"

#include "engine/mesh/gltf_loader.h"
#include "engine/scene/model_images.h"

namespace texel {

Material gltfMaterial(const GltfModel& model, int index, const std::string& technique) {
    Material m;
    // glTF's default material (spec 3.9.1): white, no texture.
    m.texture = "white";
    if (index < 0) return m;
    const GltfMaterial& g = model.materials.at(size_t(index));
    m.color = glm::vec3(g.baseColorFactor); // alpha: alpha modes are not drawn yet
    if (g.baseColorImage >= 0 && g.baseColorTexCoord == 0)
        m.texture = modelImageName({model.path, g.baseColorImage});
    // Only the forward technique takes every filter name; the others sample trilinearly and
    // refuse anything else, so they keep the default.
    if (technique == "forward") m.filter = g.baseColorSampler.filter;
    // The normal technique's map (passes/normal): glTF's maps are OpenGL-convention, its
    // default normal_green; the scale is baked into the uploaded map.
    if (technique == "normal" && g.normalImage >= 0 && g.normalTexCoord == 0)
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

} // namespace texel
