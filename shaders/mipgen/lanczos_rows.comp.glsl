#version 460
// The horizontal half of the separable Lanczos reduction (lanczos_taps.inc): source level
// n_x x n_y -> linear RGBA32F m_x x n_y, every layer.
// The source is decoded once per tap here (sRGB codes to linear light), so the vertical half
// (lanczos_columns.comp.glsl) filters linear floats. Two 1D passes take 2 x ~8 taps per texel
// where one 2D pass took ~64, each decoded again.
// Built as the variants lanczos_rows_<format> (shaders/CMakeLists.txt), which define FMT (rgba8,
// rgba16f, rgba32f).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, FMT) uniform readonly image2DArray srcLevel;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray rows;

layout(push_constant) uniform Params {
    ivec2 srcSize;
    ivec2 dstSize; // of the mip level being made
    uint filterMode; // 1 (Lanczos); the layout is the box shaders'
    uint srgb;     // 1: the rgba8 bytes are sRGB codes
} pc;

#include "srgb.glsl"
#include "lanczos_taps.inc"

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.srcSize.y) return;
    int first;
    float w[MAX_TAPS];
    int count = lanczosTaps(p.x, pc.srcSize.x, pc.dstSize.x, first, w);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < count; ++i) {
        vec4 t = imageLoad(srcLevel, ivec3(clamp(first + i, 0, pc.srcSize.x - 1), p.y, p.z));
        if (pc.srgb != 0u) t.rgb = srgbToLinear(t.rgb);
        sum += w[i] * t;
    }
    imageStore(rows, p, sum);
}
