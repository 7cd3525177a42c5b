#pragma once
// CPU mirrors of shaders/common/frame.glsl: the per-frame uniform block and per-draw push
// constants of the mesh passes. Layouts are std140/std430 with vec4-only members, so the
// C++ structs match without padding rules to remember.
#include "engine/scene/scene.h"

#include <glm/glm.hpp>

namespace texel {

constexpr int kMaxLights = 4;

struct FrameUniforms {
    glm::mat4 viewProj;
    glm::vec4 cameraPosition;
    glm::vec4 lightVector[kMaxLights]; // w = 0 directional (travel direction), 1 point (position)
    glm::vec4 lightColor[kMaxLights];
    glm::ivec4 lightCount;
};

struct DrawConstants {
    glm::mat4 model;
    glm::vec4 color;
    glm::vec4 shading;     // ambient, specular, shininess, unused
    glm::vec4 uvTransform; // scale xy
};
static_assert(sizeof(DrawConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

// Vulkan-convention projection: right-handed view looking down -Z, depth in [0,1], and the
// y axis flipped so +Y is up in the image.
glm::mat4 viewMatrix(const Camera& camera);
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

FrameUniforms makeFrameUniforms(const Scene& scene, float aspect);
DrawConstants makeDrawConstants(const MeshInstance& mesh);

} // namespace texel
