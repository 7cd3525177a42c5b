#version 460
#extension GL_GOOGLE_include_directive : require
// Evaluates noise.glsl at a list of points, so a test compares it with the CPU reference
// (tests/conformance/noise_test.cpp): per point, gradient noise, fBm, turbulence and value
// noise, each vec4(value, gradient).
#include "../common/noise.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) readonly buffer Points {
    vec4 points[];
};
layout(set = 0, binding = 1) writeonly buffer Results {
    vec4 results[]; // 4 per point: noise, fbm, turbulence, value noise
};

layout(push_constant) uniform Push {
    ivec4 counts;  // x points, y octaves, z seed (bits), w unused
    vec4 octave;   // x lacunarity, y gain
} pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(pc.counts.x)) return;
    vec3 p = points[i].xyz;
    uint seed = uint(pc.counts.z);
    results[4 * i + 0] = gradientNoise(p, seed);
    results[4 * i + 1] = fbmNoise(p, pc.counts.y, pc.octave.x, pc.octave.y, seed);
    results[4 * i + 2] = turbulenceNoise(p, pc.counts.y, pc.octave.x, pc.octave.y, seed);
    results[4 * i + 3] = valueNoise(p, seed);
}
