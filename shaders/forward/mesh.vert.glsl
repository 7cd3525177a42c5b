#version 460
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUV;

#define TEXEL_MESH_VARYINGS_OUT
#include "mesh_varyings.glsl"

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    // Inverse transpose keeps normals perpendicular under non-uniform scale.
    worldNormal = transpose(inverse(mat3(draw.model))) * inNormal;
    uv = inUV;
    objectPosition = inPosition;
    objectNormal = inNormal;
    gl_Position = frame.viewProj * world;
}
