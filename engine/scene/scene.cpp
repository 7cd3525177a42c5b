#include "engine/scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace texel {

glm::mat4 MeshInstance::transform() const {
    glm::mat4 m = glm::translate(glm::mat4(1.f), translate);
    // Rotating X first means its matrix is rightmost.
    m = glm::rotate(m, glm::radians(rotate.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate.x), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

const std::vector<std::string>& builtinTextureNames() {
    static const std::vector<std::string> names{"checker", "uv-grid", "stripes", "white"};
    return names;
}

bool isBuiltinTexture(const std::string& name) {
    const auto& names = builtinTextureNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<std::string>& shapeNames() {
    static const std::vector<std::string> names{"plane", "cube", "sphere", "cylinder", "torus"};
    return names;
}

const std::vector<std::string>& textureFilterNames() {
    static const std::vector<std::string> names{"nearest", "bilinear", "trilinear", "anisotropic"};
    return names;
}

} // namespace texel
