#pragma once
// The shadow-map layers a scene's lights make, as the debug view and the script's "view shadow"
// name them.
#include "engine/render/gpu_scene.h"
#include "engine/scene/scene.h"

#include <cstdint>
#include <string>

namespace texel {

// The shadow-map layers the scene's lights make (passes/shadow: one per shadowed directional
// light, six per point light).
uint32_t shadowLayerCount(const Scene& scene);

// ": light L, world to clip [m00 m01 ...]" (column-major, as glm stores it) for a shadow-map
// layer: the projection its texels were rendered with (passes/shadow's plan), so a script's
// reader can find where a point of the scene lands in it. Empty for a layer the scene lacks.
std::string shadowLayerText(const GpuScene& scene, uint32_t layer);

} // namespace texel
