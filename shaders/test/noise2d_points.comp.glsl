#version 460
#extension GL_GOOGLE_include_directive : require
// Evaluates noise2d.glsl at a list of points, so a test compares it with the CPU reference
// (tests/conformance/noise2d_test.cpp): per point vec4(value, gradient, 0).
#include "../common/noise2d.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) readonly buffer Points {
    vec4 points[]; // xy
};
layout(set = 0, binding = 1) writeonly buffer Results {
    vec4 results[];
};

layout(push_constant) uniform Push {
    ivec4 counts; // x points, y seed (bits)
} pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(pc.counts.x)) return;
    results[i] = vec4(gradientNoise2d(points[i].xy, uint(pc.counts.y)), 0.0);
}
