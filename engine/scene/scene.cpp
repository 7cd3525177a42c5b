#include "engine/scene/scene.h"

#include "engine/mesh/gltf_loader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace texel {

glm::mat4 MeshInstance::transform() const {
    glm::mat4 m = glm::translate(glm::mat4(1.f), translate);
    // Rotating X first means its matrix is rightmost.
    m = glm::rotate(m, glm::radians(rotate.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate.x), glm::vec3(1, 0, 0));
    m = glm::scale(m, scale);
    return model ? m * model->draws.at(size_t(modelDraw)).transform : m;
}

const std::vector<std::string>& builtinTextureNames() {
    // All are evaluated per fragment (shaders/common/function_textures.glsl).
    static const std::vector<std::string> names{"checker", "uv-grid", "stripes", "white", "grid"};
    return names;
}

bool isFunctionTexture(const std::string& name) {
    const auto& names = builtinTextureNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

bool isBakedTexture(const std::string& name) {
    return name.starts_with(kBakedTexturePrefix) &&
           isFunctionTexture(name.substr(kBakedTexturePrefix.size()));
}

const std::vector<std::string>& solidTextureNames() {
    // shaders/common/solid_textures.glsl's TEXEL_SOLID_* order, from 1.
    static const std::vector<std::string> names{
        "noise",    "fbm",   "turbulence", "wood",      "marble",      "sines",
        "spectral", "sweep", "spectral3d", "checker3d", "value-noise", "noise2d"};
    return names;
}

bool isSolidTexture(const std::string& name) {
    const auto& names = solidTextureNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

bool isBuiltinTexture(const std::string& name) {
    return isFunctionTexture(name) || isBakedTexture(name) || isSolidTexture(name);
}

const std::vector<std::string>& shapeNames() {
    static const std::vector<std::string> names{"plane",    "cube",  "sphere",
                                                "cylinder", "torus", "teapot"};
    return names;
}

const std::vector<std::string>& textureFilterNames() {
    static const std::vector<std::string> names{"nearest",     "bilinear", "trilinear",
                                                "anisotropic", "sat",      "reference"};
    return names;
}

const std::vector<std::string>& mappingNames() {
    static const std::vector<std::string> names{"uv",        "planar", "cylindrical",
                                                "spherical", "cube",   "triplanar"};
    return names;
}

const std::vector<std::string>& mappingInverseNames() {
    static const std::vector<std::string> names{"exact", "lecture"};
    return names;
}

const std::vector<std::string>& seamHandlingNames() {
    static const std::vector<std::string> names{"fixed", "naive"};
    return names;
}

const std::string& nameOf(Mapping m) {
    return mappingNames().at(size_t(m));
}

const std::vector<std::string>& decalPatternNames() {
    static const std::vector<std::string> names{"solid", "dome", "box"};
    return names;
}

const std::vector<std::string>& decalKindNames() {
    static const std::vector<std::string> names{"polygon", "projected"};
    return names;
}

const std::vector<std::string>& decalOutlineNames() {
    static const std::vector<std::string> names{"quad", "hull", "traced"};
    return names;
}

std::vector<RunInput> sceneInputFiles(const Scene& scene) {
    std::vector<RunInput> inputs;
    if (!scene.file.empty()) inputs.push_back({"the scene file", scene.file});
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const MeshInstance& mesh = scene.meshes[i];
        const std::string prefix = "mesh." + std::to_string(i);
        if (!mesh.file.empty()) inputs.push_back({prefix + ".file", mesh.file});
        if (!isBuiltinTexture(mesh.material.texture))
            inputs.push_back({prefix + ".material.texture", mesh.material.texture});
        for (const ParamImage& image : mesh.material.params.images())
            inputs.push_back({prefix + ".material." + image.param, image.path});
    }
    for (size_t i = 0; i < scene.decals.size(); ++i)
        if (!scene.decals[i].patternImage.empty())
            inputs.push_back(
                {"decal." + std::to_string(i) + ".pattern", scene.decals[i].patternImage});
    const Environment& env = scene.environment;
    if (env.source == Environment::Source::File) inputs.push_back({"environment.file", env.file});
    if (env.source == Environment::Source::Faces)
        for (const std::filesystem::path& face : env.faces)
            inputs.push_back({"environment.faces", face});
    return inputs;
}

} // namespace texel
