#version 460
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(set = 0, binding = 1) uniform sampler2D baseTexture; // sRGB formats decode to linear

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;

layout(location = 0) out vec4 outColor; // linear HDR radiance

void main() {
    vec3 albedo = texture(baseTexture, uv).rgb * draw.color.rgb;
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    outColor = vec4(blinnPhong(albedo, worldPosition, n), 1.0);
}
