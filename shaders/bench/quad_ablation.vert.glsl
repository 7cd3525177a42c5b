#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (BM_PeerQuadAblation's VIEW_VS row): the forward pass's vertex shader
// (shaders/forward/mesh.vert.glsl) that also hands the fragment stage the vector to the eye
// (location 5), as the peer's texture.vert does, so quad_ablation.frag.glsl's VIEW_VS variant
// need not form eye - position per pixel.
#include "../common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUV;

#define TEXEL_MESH_VARYINGS_OUT
#include "../common/mesh_varyings.glsl"
layout(location = 5) out vec3 toEye;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = transpose(inverse(mat3(draw.model))) * inNormal;
    uv = inUV;
    objectPosition = inPosition;
    objectNormal = inNormal;
    toEye = frame.cameraPosition.xyz - world.xyz;
    gl_Position = frame.viewProj * world;
}
