#version 460
// Integer SAT, strip path for RGBA8 with width % (32 * K) == 0: as strips.comp.glsl (channels = 4,
// full strips), but a workgroup of 8 (one subgroup on lavapipe) owns K adjacent 32-texel strips,
// so each row step reads 128 * K and writes 512 * K contiguous bytes (see strips_blocked).
#extension GL_GOOGLE_include_directive : require
#include "strip_common.inc"

layout(set = 0, binding = 1) readonly buffer Offsets4 { uvec4 offsets4[]; };
layout(set = 0, binding = 2) writeonly buffer Table4 { uvec4 table4[]; };

const uint K = 4u;

void main() {
    uint strip0 = gl_WorkGroupID.x * K;
    uint first = strip0 * 32u + gl_LocalInvocationID.x * 4u; // texel index in row 0
    uint w = uint(pc.width), strips = uint(pc.strips);
    uvec4 c[4u * K];
    for (uint k = 0u; k < 4u * K; ++k) c[k] = uvec4(0u);
    for (uint y = 0u; y < uint(pc.height); ++y) {
        uint row = y * w + first, off = y * strips + strip0;
        for (uint k = 0u; k < K; ++k) {
            uint i = row + 32u * k;
            uvec4 t0 = bytes(src[i]), t1 = bytes(src[i + 1u]), t2 = bytes(src[i + 2u]),
                  t3 = bytes(src[i + 3u]);
            t1 += t0;
            t2 += t1;
            t3 += t2;
            uvec4 before = subgroupExclusiveAdd(t3) + offsets4[off + k];
            c[4u * k] += t0 + before;
            c[4u * k + 1u] += t1 + before;
            c[4u * k + 2u] += t2 + before;
            c[4u * k + 3u] += t3 + before;
            table4[i] = c[4u * k];
            table4[i + 1u] = c[4u * k + 1u];
            table4[i + 2u] = c[4u * k + 2u];
            table4[i + 3u] = c[4u * k + 3u];
        }
    }
}
