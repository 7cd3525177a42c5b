#version 460
// One mip level from the level above it, every layer (gl_GlobalInvocationID.z = layer).
// Built as the variants downsample_<format>[_srgb][_even] (shaders/CMakeLists.txt), which define:
//   FMT   the storage format qualifier of the level views: rgba8, rgba16f or rgba32f
//   SRGB  1: the rgba8 bytes are sRGB codes — decoded, filtered in linear light, re-encoded
//         (IEC 61966-2-1, srgb.glsl); 0: linear data
//   EVEN  1: both source dimensions are even and the filter is the box: the plain 2x2 average
//         (most levels of most textures); 0: the general path below (filterMode 0/2/3).
// Filters (general path, per axis n source texels -> m = max(1, n/2)):
//   0 box     — n even: taps 2d, 2d+1 with weights 1/2, 1/2; n odd (n = 2m+1): taps 2d, 2d+1,
//               2d+2 with weights (m-d)/n, m/n, (d+1)/n, the area each source texel shares
//               with destination texel d (polyphase box; no texel dropped or counted twice);
//               n = 1: the texel itself.
//   2 min / 3 max — over the box filter's taps (conservative height-map bounds).
// Why this shape (lavapipe, docs/antialiasing.md): format-qualified imageLoad instead of
// texelFetch through a sampler, polynomial fits instead of pow(), and one small shader per
// format and path (llvmpipe pays for a shader's size in every workgroup).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, FMT) uniform readonly image2DArray srcLevel;
layout(set = 0, binding = 1, FMT) uniform writeonly image2DArray dstLevel;

layout(push_constant) uniform Params {
    ivec2 srcSize;
    ivec2 dstSize;
    uint filterMode;
    uint srgb; // SRGB decides; kept for the layout
} pc;

#if SRGB
#include "srgb.glsl"
vec4 load(int x, int y, int layer) {
    vec4 t = imageLoad(srcLevel, ivec3(x, y, layer));
    return vec4(srgbToLinear(t.rgb), t.a);
}
vec4 encode(vec4 v) {
    vec3 l = clamp(v.rgb, 0.0, 1.0);
    return vec4(linearToSrgb(l), v.a);
}
#else
vec4 load(int x, int y, int layer) { return imageLoad(srcLevel, ivec3(x, y, layer)); }
vec4 encode(vec4 v) { return v; }
#endif

#if EVEN
void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.dstSize.y) return;
    ivec2 s = 2 * p.xy;
    vec4 result = 0.25 * (load(s.x, s.y, p.z) + load(s.x + 1, s.y, p.z) +
                          load(s.x, s.y + 1, p.z) + load(s.x + 1, s.y + 1, p.z));
    imageStore(dstLevel, p, encode(result));
}
#else
// Box taps of destination index d on one axis: first source index and three weights.
void boxTaps(int d, int n, int m, out int first, out vec3 w) {
    first = min(2 * d, n - 1);
    if (n == 1) w = vec3(1.0, 0.0, 0.0);
    else if ((n & 1) == 0) w = vec3(0.5, 0.5, 0.0);
    else w = vec3(float(m - d), float(m), float(d + 1)) / float(n);
}

vec4 reduce(vec4 acc, vec4 t, float w) {
    if (w <= 0.0) return acc;
    return pc.filterMode == 2u ? min(acc, t) : pc.filterMode == 3u ? max(acc, t) : acc + w * t;
}

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.dstSize.y) return;
    int fx, fy;
    vec3 wx, wy;
    boxTaps(p.x, pc.srcSize.x, pc.dstSize.x, fx, wx);
    boxTaps(p.y, pc.srcSize.y, pc.dstSize.y, fy, wy);
    // Unrolled 3x3 (zero weights skipped); min/max start from the first tap.
    vec4 result = pc.filterMode == 0u ? vec4(0.0) : load(fx, fy, p.z);
    for (int j = 0; j < 3; ++j) {
        float w = j == 0 ? wy.x : j == 1 ? wy.y : wy.z;
        if (w <= 0.0) continue;
        int y = fy + j;
        result = reduce(result, load(fx, y, p.z), w * wx.x);
        if (wx.y > 0.0) result = reduce(result, load(fx + 1, y, p.z), w * wx.y);
        if (wx.z > 0.0) result = reduce(result, load(fx + 2, y, p.z), w * wx.z);
    }
    imageStore(dstLevel, p, encode(result));
}
#endif
