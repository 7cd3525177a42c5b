#version 460
#extension GL_GOOGLE_include_directive : require
// Level 0 of a 2D map of the environment from its cube (level 0, bilinear): MAP 0 the lat-long
// map (cube -> lat-long, for env_lookup = "latlong" when the source was faces), MAP 1 the
// sphere map (Miller and Hoffman's mirror ball, env_lookup = "spheremap"). One texel per
// invocation.
#include "environment.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(constant_id = 0) const int MAP = 0;

layout(set = 0, binding = 0) uniform samplerCube cube;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray map;

layout(push_constant) uniform Params {
    ivec2 size;
} pc;

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= pc.size.x || id.y >= pc.size.y) return;
    vec2 uv = (vec2(id) + 0.5) / vec2(pc.size);
    vec3 d;
    if (MAP == 0)
        d = envLatLongDirection(uv);
    else
        d = envSphereMapDirection(uv);
    imageStore(map, ivec3(id, 0), vec4(textureLod(cube, envCubeVector(d), 0.0).rgb, 1.0));
}
