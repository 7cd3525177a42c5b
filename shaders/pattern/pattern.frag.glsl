#version 460
#extension GL_GOOGLE_include_directive : require
// The pattern technique: texture mapping of a decal pattern (shaders/decal/patterns.inc), the
// lecture's second way of simulating surface detail beside detail polygons and bump mapping
// (the `detail-methods` scene). The pattern tiles s = R(uv_rotate) diag(uv_scale) uv, one tile
// per unit like the height fields; albedo = mix(white, material colour * tint, alpha);
// Blinn-Phong lit with shadows. PATTERN is TEXEL_DECAL_*; variants: IMAGE=0 the built-in
// functions, IMAGE=1 an image pattern at binding 6 (sampled with repeat addressing and the
// derivatives of s itself, not of fract(s), so tile seams pick no coarse mip level).
#define PATTERN_BINDING 6 // the technique bindings 6-14 (the material module owns 1-5)
#include "lighting.glsl"
#include "../decal/patterns.inc"

layout(constant_id = 0) const int PATTERN = TEXEL_DECAL_DOME;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;

layout(location = 0) out vec4 outColor;

void main() {
    vec2 s = mat2(draw.uvTransform.xy, draw.uvTransform.zw) * uv;
    vec4 pattern = decalPattern(PATTERN, fract(s), dFdx(s), dFdy(s));
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    vec3 albedo = mix(vec3(1.0), draw.color.rgb * pattern.rgb, pattern.a);
    outColor = frameOutput(blinnPhong(albedo, worldPosition, n));
}
