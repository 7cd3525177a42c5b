#pragma once
// The set-up both silhouette shadow tests share (displacement_silhouette_test: a displaced
// sphere's shadow; parallax_silhouette_test: a relief-carved sphere's): a unit sphere at
// kShadowSphereCentre over a white, unlit 3 x 3 floor under a shadow-casting sun, and a camera
// looking down at the shadow (around (-0.42, 0, -0.28)) past the sphere. The CPU references cast
// their shadow rays along kShadowToLight and their pixel rays from kShadowCamera; the TOML says
// the same.
#include "engine/scene/scene.h"

#include <glm/glm.hpp>

namespace texel::test {

inline const glm::dvec3 kShadowSphereCentre(0.0, 1.4, 0.0);
inline const glm::dvec3 kShadowToLight = -glm::normalize(glm::dvec3(-0.3, -1.0, -0.2));
inline const Camera kShadowCamera{{-0.3f, 4.6f, 2.4f}, {-0.42f, 0.0f, -0.28f}, {0, 1, 0}, 36.0f};

// The camera, the sun and the floor as scene TOML; the sphere's [[mesh]] (translate =
// [0.0, 1.4, 0.0]) and [output] follow.
inline constexpr const char* kShadowCameraSunAndFloor = R"([camera]
position = [-0.3, 4.6, 2.4]
target = [-0.42, 0.0, -0.28]
fov = 36
[[light]]
type = "directional"
direction = [-0.3, -1.0, -0.2]
shadow = true
shadow_map_size = 2048
[[mesh]]
shape = "plane"
scale = [3.0, 1.0, 3.0]
[mesh.material]
technique = "forward"
texture = "white"
ambient = 0.0
specular = 0.0
)";

} // namespace texel::test
