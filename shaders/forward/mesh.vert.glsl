#version 460
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUV;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;
// Object space, for the projection mappings computed per fragment (mapping.glsl).
layout(location = 3) out vec3 objectPosition;
layout(location = 4) out vec3 objectNormal;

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
