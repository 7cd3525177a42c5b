#version 460
#extension GL_GOOGLE_include_directive : require
// Level 0 of the environment's cube from its lat-long map: each face texel's centre direction
// (environment.glsl), the map sampled bilinearly there (u repeats across the -Z/+Z seam).
// One texel per invocation, every face (gl_GlobalInvocationID.z = layer).
#include "environment.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0) uniform sampler2D latLong;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray cube;

layout(push_constant) uniform Params {
    int faceSize;
} pc;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= pc.faceSize || id.y >= pc.faceSize) return;
    vec2 st = (vec2(id.xy) + 0.5) / float(pc.faceSize) * 2.0 - 1.0;
    vec3 d = envCubeDirection(id.z, st);
    imageStore(cube, id, vec4(textureLod(latLong, envLatLongUV(d), 0.0).rgb, 1.0));
}
