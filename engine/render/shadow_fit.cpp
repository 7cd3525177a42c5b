#include "engine/render/shadow_fit.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace texel {

glm::mat4 fitDirectionalShadow(glm::vec3 direction, const Bounds& bounds) {
    const glm::vec3 d = glm::normalize(direction);
    const glm::vec3 center = bounds.center();
    const float radius = std::max(glm::length(bounds.size()) * 0.5f, 1e-3f);
    const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAtRH(center - d * (2.0f * radius), center, up);
    // The box's corners in light view space give the tightest axis-aligned ortho volume.
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 c((corner & 1) ? bounds.max.x : bounds.min.x,
                          (corner & 2) ? bounds.max.y : bounds.min.y,
                          (corner & 4) ? bounds.max.z : bounds.min.z);
        const glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    // A small margin keeps the PCF kernel of edge texels inside the map, and the depth range
    // open so the farthest receiver is not clipped.
    const float margin = 0.01f * radius;
    lo -= glm::vec3(margin);
    hi += glm::vec3(margin);
    // The view looks down -Z: near = -(largest z), far = -(smallest z).
    return glm::orthoRH_ZO(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z) * view;
}

std::array<glm::mat4, 6> fitPointShadow(glm::vec3 position, const Bounds& bounds) {
    float farthest = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 c((corner & 1) ? bounds.max.x : bounds.min.x,
                          (corner & 2) ? bounds.max.y : bounds.min.y,
                          (corner & 4) ? bounds.max.z : bounds.min.z);
        farthest = std::max(farthest, glm::length(c - position));
    }
    const float far = std::max(farthest * 1.01f, 1e-2f), near = far * 1e-3f;
    const glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, near, far);
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::array<glm::mat4, 6> faces;
    for (int f = 0; f < 6; ++f) {
        const glm::vec3 up = std::abs(axes[f].y) > 0.5f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        faces[f] = projection * glm::lookAtRH(position, position + axes[f], up);
    }
    return faces;
}

} // namespace texel
