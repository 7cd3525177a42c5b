#version 460
#extension GL_GOOGLE_include_directive : require
// The pattern technique: texture mapping of a decal pattern (shaders/decal/patterns.inc), the
// lecture's second way of simulating surface detail beside detail polygons and bump mapping
// (the `detail-methods` scene). The pattern tiles s = R(uv_rotate) diag(uv_scale) uv, one tile
// per unit like the height fields; albedo = mix(white, material colour, alpha); Blinn-Phong lit
// with shadows. PATTERN is TEXEL_DECAL_*.
#include "lighting.glsl"
#include "../decal/patterns.inc"

layout(constant_id = 0) const int PATTERN = TEXEL_DECAL_DOME;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;

layout(location = 0) out vec4 outColor;

void main() {
    vec2 s = mat2(draw.uvTransform.xy, draw.uvTransform.zw) * uv;
    float alpha = decalAlpha(PATTERN, fract(s));
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    outColor = vec4(blinnPhong(mix(vec3(1.0), draw.color.rgb, alpha), worldPosition, n), 1.0);
}
