#version 460
#extension GL_GOOGLE_include_directive : require
// Detail polygons (passes/decal): the pattern's alpha at the polygon's decal coordinates (its
// uv), the decal colour (times an image pattern's RGB) lit like the surface it lies on
// (Blinn-Phong with shadows, the target's interpolated normal), blended over it ("over",
// straight alpha). PATTERN is TEXEL_DECAL_*; variants: IMAGE=0 the built-in functions, IMAGE=1
// an image pattern at binding 1.
#define PATTERN_BINDING 1
#include "lighting.glsl"
#include "patterns.inc"

layout(constant_id = 0) const int PATTERN = TEXEL_DECAL_SOLID;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 st;

layout(location = 0) out vec4 outColor; // linear HDR radiance, alpha = coverage

void main() {
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    // Derivatives and lighting first: the shadow lookup takes derivatives too (uniform control
    // flow).
    vec4 pattern = decalPattern(PATTERN, st, dFdx(st), dFdy(st));
    vec3 lit = blinnPhong(draw.color.rgb * pattern.rgb, worldPosition, n);
    outColor = vec4(lit, pattern.a * draw.color.a);
}
