#version 460
// Three box-filtered mip levels in one dispatch, for a source level whose width and height are
// multiples of 8 (every layer, gl_GlobalInvocationID.z = layer). Each invocation owns an 8x8 tile
// of the source and writes its 4x4, 2x2 and 1x1 texels of the next three levels, keeping each
// level's values in registers for the next one: the single-pass-downsampler idea (AMD FidelityFX
// SPD) without its shared memory and barriers, which are expensive on lavapipe (LAVAPIPE.md).
// Only the source level is read from memory, once.
// Each value is rounded to the stored format before it feeds the next level (stored()), so the
// result is the chain of stored levels that the per-level shaders compute (within 1 LSB / 4 half
// ULPs: lavapipe's own format conversions round slightly differently).
// Built as the variants downsample_levels3_<format>[_srgb] (shaders/CMakeLists.txt), which define
// FMT (rgba8, rgba16f, rgba32f), SRGB (1: the rgba8 bytes are sRGB codes), UNORM8 (1: 8-bit
// normalized) and HALF (1: 16-bit float).
// Workgroups are 8x1, so a workgroup's invocations read 8 adjacent source rows (8x8 keeps 64 rows
// in flight and measured slower). Measured alternatives, dropped (docs/antialiasing.md): one
// bilinear tap per 2x2 block on the sRGB view (the sampler decodes, then filters) cost the same
// CPU time as four imageLoads decoded by hand; reading level 0 from a buffer copy (four texels
// per load) cost more, copy included.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

layout(set = 0, binding = 0, FMT) uniform readonly image2DArray srcLevel;
layout(set = 0, binding = 1, FMT) uniform writeonly image2DArray dstLevel1;
layout(set = 0, binding = 2, FMT) uniform writeonly image2DArray dstLevel2;
layout(set = 0, binding = 3, FMT) uniform writeonly image2DArray dstLevel3;

layout(push_constant) uniform Params {
    ivec2 dstSize; // of the third level written
} pc;

#if SRGB
#include "srgb.glsl"
vec4 decode(vec4 t) { return vec4(srgbToLinear(t.rgb), t.a); }
vec4 encode(vec4 v) { return vec4(linearToSrgb(clamp(v.rgb, 0.0, 1.0)), v.a); }
#else
vec4 decode(vec4 t) { return t; }
vec4 encode(vec4 v) { return v; }
#endif

// The value a stored texel reads back as (what the next level's per-level shader would load).
vec4 stored(vec4 e) {
#if UNORM8
    return floor(clamp(e, 0.0, 1.0) * 255.0 + 0.5) * (1.0 / 255.0);
#elif HALF
    return vec4(unpackHalf2x16(packHalf2x16(e.xy)), unpackHalf2x16(packHalf2x16(e.zw)));
#else
    return e;
#endif
}

// Level-1 texel d (linear light, as stored) from its 2x2 source texels; stores it.
vec4 level1(ivec2 d, int layer) {
    ivec2 s = 2 * d;
    vec4 e = encode(0.25 * (decode(imageLoad(srcLevel, ivec3(s, layer))) +
                            decode(imageLoad(srcLevel, ivec3(s.x + 1, s.y, layer))) +
                            decode(imageLoad(srcLevel, ivec3(s.x, s.y + 1, layer))) +
                            decode(imageLoad(srcLevel, ivec3(s.x + 1, s.y + 1, layer)))));
    imageStore(dstLevel1, ivec3(d, layer), e);
    return decode(stored(e));
}

vec4 level2(ivec2 d, int layer) {
    ivec2 s = 2 * d;
    vec4 e = encode(0.25 * (level1(s, layer) + level1(s + ivec2(1, 0), layer) +
                            level1(s + ivec2(0, 1), layer) + level1(s + ivec2(1, 1), layer)));
    imageStore(dstLevel2, ivec3(d, layer), e);
    return decode(stored(e));
}

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.dstSize.y) return;
    ivec2 s = 2 * p.xy;
    vec4 e = encode(0.25 * (level2(s, p.z) + level2(s + ivec2(1, 0), p.z) +
                            level2(s + ivec2(0, 1), p.z) + level2(s + ivec2(1, 1), p.z)));
    imageStore(dstLevel3, p, e);
}
