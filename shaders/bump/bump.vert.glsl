#version 460
#extension GL_GOOGLE_include_directive : require
// The bump technique's vertex shader: the world position for lighting, and the object-space
// frame (uv, position, normal, tangent) the fragment shader builds Pu, Pv and N from.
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
layout(location = 5) flat out int bezierPatch;      // SURFACE teapot: the Bezier patch drawn

layout(constant_id = 4) const int VERTICES_PER_PATCH = 81; // GpuMesh::verticesPerPatch

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    uv = inUV;
    objectPosition = inPosition;
    objectNormal = inNormal;
    objectTangent = inTangent;
    bezierPatch = gl_VertexIndex / VERTICES_PER_PATCH; // the teapot's patches own consecutive vertices
    gl_Position = frame.viewProj * world;
}
