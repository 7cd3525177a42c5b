#version 460
#extension GL_GOOGLE_include_directive : require
// The parallax family's vertex shader: bump's outputs (world position, uv, object-space frame)
// and the eye in object space, where the fragment shader marches the view ray (the height
// field is in object units along the object-space normal, as displacement moves it).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUV;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 objectPosition;
layout(location = 3) out vec3 objectNormal;
layout(location = 4) out vec4 objectTangent; // w: bitangent = w * cross(N, T), along dP/dv
layout(location = 5) flat out vec3 objectEye;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    uv = inUV;
    objectPosition = inPosition;
    objectNormal = inNormal;
    objectTangent = inTangent;
    // The same for every vertex of the draw; a vertex is far cheaper than a fragment here.
    objectEye = (inverse(draw.model) * vec4(frame.cameraPosition.xyz, 1.0)).xyz;
    gl_Position = frame.viewProj * world;
}
