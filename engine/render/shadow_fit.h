#pragma once
// The light-space projections of shadow maps, fitted to the world bounds of the scene so every
// caster and receiver is inside the map. Directional: orthographic, looking along the light's
// travel direction (no caster is clipped by the near plane). Point: six cube-face perspectives.
#include "engine/mesh/mesh.h"

#include <glm/glm.hpp>

#include <array>

namespace texel {

// World -> clip space of the map (Vulkan conventions: depth 0..1, x/y in -1..1; texture
// coordinate = ndc.xy * 0.5 + 0.5, no y flip, as lighting.glsl samples it). `direction` is
// the direction light travels; `bounds` must not be empty of volume in every axis at once.
glm::mat4 fitDirectionalShadow(glm::vec3 direction, const Bounds& bounds);

// A point light's six cube faces (+X, -X, +Y, -Y, +Z, -Z): 90-degree perspective views from
// `position` along each axis, far plane just past the bounds' farthest corner, near plane a
// small fraction of that (casters closer to the light than it do not cast).
std::array<glm::mat4, 6> fitPointShadow(glm::vec3 position, const Bounds& bounds);

} // namespace texel
