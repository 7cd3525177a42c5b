#pragma once
// Independent CPU camera model for reference images: one ray per pixel centre, built from the
// scene's camera description alone (no projection matrix), so a wrong matrix on the GPU path
// cannot be mirrored by the reference.
#include "engine/scene/scene.h"

#include <glm/glm.hpp>

#include <cmath>

namespace texel::test {

struct Ray {
    glm::vec3 origin, direction; // direction normalized
};

// Pixel (x, y) with y = 0 the top row of the image, sampled at its centre.
inline Ray pixelRay(const Camera& c, uint32_t width, uint32_t height, uint32_t x, uint32_t y) {
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float halfH = std::tan(glm::radians(c.fov) * 0.5f);
    const float halfW = halfH * float(width) / float(height);
    const float sx = (2.0f * (float(x) + 0.5f) / float(width) - 1.0f) * halfW;
    const float sy = (1.0f - 2.0f * (float(y) + 0.5f) / float(height)) * halfH;
    return {c.position, glm::normalize(forward + sx * right + sy * up)};
}

} // namespace texel::test
