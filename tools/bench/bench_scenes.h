#pragma once
// Scenes that more than one benchmark draws, written once so that their figures stay
// comparable (BENCHMARKS.md compares envmap's frames with texel-bench-techniques' forward).
#include <string_view>

namespace texel::bench {

// A floor, a sphere and a torus under a directional and a point light at 1280x720, each
// textured with a uv-grid image (texel-bench-techniques, texel-bench-envmap). A case changes
// it with --set material.KEY=V.
inline constexpr std::string_view kFloorSphereTorusScene = R"(
[camera]
position = [0.0, 2.4, 4.6]
target = [0.0, 0.4, 0.0]
fov = 42
[[light]]
type = "directional"
direction = [-0.7, -0.6, -0.4]
[[light]]
type = "point"
position = [2.0, 2.5, 2.5]
intensity = 1.5
[[mesh]]
shape = "plane"
scale = [3.0, 1.0, 2.2]
[mesh.material]
texture = "baked:uv-grid"
uv_scale = [6.0, 4.0]
[[mesh]]
shape = "sphere"
translate = [-1.0, 0.8, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
texture = "baked:uv-grid"
uv_scale = [8.0, 4.0]
[[mesh]]
shape = "torus"
translate = [1.2, 0.6, 0.2]
rotate = [60.0, 0.0, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
texture = "baked:uv-grid"
uv_scale = [8.0, 3.0]
[output]
width = 1280
height = 720
)";

} // namespace texel::bench
