#version 460
// The vertical half of the separable Lanczos reduction (lanczos_taps.inc): the linear RGBA32F
// rows of lanczos_rows.comp.glsl (m_x x n_y) -> mip level m_x x m_y, every layer; sRGB re-encoded,
// written through the level's storage view (without a format: one shader for every format).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2DArray rows;
layout(set = 0, binding = 1) uniform writeonly image2DArray dstLevel;

layout(push_constant) uniform Params {
    ivec2 srcSize; // of the level above (rows has srcSize.y rows)
    ivec2 dstSize;
    uint filterMode; // 1 (Lanczos); the layout is the box shaders'
    uint srgb;     // 1: encode linear light to sRGB codes
} pc;

#include "srgb.glsl"
#include "lanczos_taps.inc"

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.dstSize.y) return;
    int first;
    float w[MAX_TAPS];
    int count = lanczosTaps(p.y, pc.srcSize.y, pc.dstSize.y, first, w);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < count; ++i)
        sum += w[i] * imageLoad(rows, ivec3(p.x, clamp(first + i, 0, pc.srcSize.y - 1), p.z));
    if (pc.srgb != 0u) sum.rgb = linearToSrgb(clamp(sum.rgb, 0.0, 1.0));
    imageStore(dstLevel, p, sum);
}
