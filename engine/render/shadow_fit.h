#pragma once
// The light-space projection of a directional light's shadow map: orthographic, looking along
// the light's travel direction, fitted to the world bounds of the scene so every caster and
// receiver is inside the map (no caster is clipped by the near plane).
#include "engine/mesh/mesh.h"

#include <glm/glm.hpp>

namespace texel {

// World -> clip space of the map (Vulkan conventions: depth 0..1, x/y in -1..1; texture
// coordinate = ndc.xy * 0.5 + 0.5, no y flip, as lighting.glsl samples it). `direction` is
// the direction light travels; `bounds` must not be empty of volume in every axis at once.
glm::mat4 fitDirectionalShadow(glm::vec3 direction, const Bounds& bounds);

} // namespace texel
