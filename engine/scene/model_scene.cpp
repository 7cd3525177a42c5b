#include "engine/scene/model_scene.h"

#include "engine/core/error.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/toml_reader.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <sstream>

namespace texel {
namespace {

std::string tomlString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string vec3Text(const glm::vec3& v) {
    return "[" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + "]";
}

} // namespace

std::string modelSceneText(const std::filesystem::path& model) {
    const Bounds b = gltfBounds(loadGltf(model));
    // A bounding sphere seen whole by the vertical field of view, with a margin; from the
    // front (glTF's +Z), right and above.
    constexpr float fov = 45;
    const glm::vec3 center = b.center();
    float radius = 0.5f * glm::length(b.size());
    if (!(radius > 0)) radius = 1;
    const float distance = 1.15f * radius / std::sin(glm::radians(fov) / 2);
    const glm::vec3 eye = center + distance * glm::normalize(glm::vec3(0.55f, 0.45f, 1.0f));
    std::ostringstream toml;
    toml << "[camera]\n"
         << "position = " << vec3Text(eye) << "\n"
         << "target = " << vec3Text(center) << "\n"
         << "fov = " << fov << "\n"
         << "near = " << formatNumber((distance - radius) * 0.5f) << "\n"
         << "far = " << formatNumber((distance + radius) * 2.0f)
         << "\n\n"
         // The key light from the front left, above: its shadow falls back and to the right.
         << "[[light]]\ntype = \"directional\"\ndirection = [0.6, -1.0, -0.8]\nshadow = true\n\n"
         << "[[mesh]]\nfile = " << tomlString(std::filesystem::absolute(model).string()) << "\n";
    return toml.str();
}

Scene loadModelScene(const std::string& model, const std::vector<std::string>& overrides) {
    const std::filesystem::path path = std::filesystem::absolute(model).lexically_normal();
    Scene scene = loadSceneText(modelSceneText(path), model, path.parent_path(), overrides);
    if (scene.name.empty()) scene.name = path.stem().string();
    return scene;
}

} // namespace texel
