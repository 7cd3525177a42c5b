#version 460
// Integer SAT, strip path for R8 with width % (32 * K) == 0: as strips.comp.glsl (channels = 1,
// full strips), but a workgroup of 8 (one subgroup on lavapipe) owns K adjacent 32-texel strips,
// so each row step reads 32 * K and writes 128 * K contiguous bytes (llvmpipe's per-lane scalar
// accesses are much cheaper with that locality than with one 128-byte run per 16 KB row).
#extension GL_GOOGLE_include_directive : require
#include "strip_common.inc"

layout(set = 0, binding = 1) readonly buffer Offsets1 { uint offsets1[]; };
layout(set = 0, binding = 2) writeonly buffer Table1 { uvec4 table1x4[]; };

const uint K = 16u;

void main() {
    uint strip0 = gl_WorkGroupID.x * K;
    uint first = strip0 * 8u + gl_LocalInvocationID.x; // uvec4 index in row 0
    uint words = uint(pc.width) / 4u, strips = uint(pc.strips);
    uvec4 column[K];
    for (uint k = 0u; k < K; ++k) column[k] = uvec4(0u);
    for (uint y = 0u; y < uint(pc.height); ++y) {
        uint row = y * words + first, off = y * strips + strip0;
        for (uint k = 0u; k < K; ++k) {
            uint i = row + 8u * k;
            uvec4 b = bytes(src[i]);
            uvec4 prefix = uvec4(b.x, b.x + b.y, b.x + b.y + b.z, b.x + b.y + b.z + b.w);
            uint before = subgroupExclusiveAdd(prefix.w) + offsets1[off + k];
            column[k] += prefix + before;
            table1x4[i] = column[k];
        }
    }
}
