// The normal technique's fragment interface: its material modules, specialization constants,
// normal map, the vertex outputs it reads and its output. Shared by the technique's shader
// (normal.frag.glsl) and the normal-mapping ablation's variants (shaders/bench/
// normal_ablation.frag.glsl), which the bench swaps in for it and so must match it exactly.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "lighting.glsl"
#include "mesh_frame.glsl"
#include "surface_material.glsl"

layout(constant_id = 0) const int SURFACE = 0;
layout(constant_id = 3) const int VIEW = 0;
layout(constant_id = 4) const int GREEN = 0;

layout(set = 0, binding = 6) uniform sampler2D normalMap; // R8G8B8A8_UNORM, n_t * 0.5 + 0.5

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec4 objectTangent;

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display
