#version 460
// Integer SAT, strip path for R8 with width % (128 * K) == 0: a workgroup of 8 (one subgroup on
// lavapipe) owns K adjacent 128-texel groups and walks down them. Per row and group each
// invocation loads its 16 bytes (one uvec4), forms their prefix, adds the subgroup's exclusive
// scan of the invocations' sums and the group's offset from pass 1 (the offset of its first
// 32-texel strip) and stores 4 uvec4s of running column sums. Adjacent invocations store
// adjacent 64-byte runs, so each row step writes 512 * K contiguous bytes: measured faster than
// one invocation per strip (strips_lane, 128-byte gaps between invocations' stores) and than
// 4 texels per invocation (4x the loads and scans).
// Built as the variants strips_wide_32 and strips_wide_64 (ACCESS_64: 16-byte elements as
// u64vec2, two 64-bit accesses instead of four 32-bit ones, for devices with shaderInt64; same
// table layout).
#extension GL_GOOGLE_include_directive : require
#define SOURCE_UVEC4
#include "strip_common.inc"

layout(set = 0, binding = 1) readonly buffer Offsets1 { uint offsets1[]; };
layout(set = 0, binding = 2) writeonly buffer Table1 { VEC16 table1x4[]; };

const uint K = 4u; // sat_generator.cpp: kWideGroups

void main() {
    uint x0 = gl_WorkGroupID.x * (128u * K); // first texel of the block
    uint lane = gl_LocalInvocationID.x, w = uint(pc.width), strips = uint(pc.strips);
    uvec4 col[4u * K];
    for (uint k = 0u; k < 4u * K; ++k) col[k] = uvec4(0u);
    for (uint y = 0u; y < uint(pc.height); ++y) {
        for (uint k = 0u; k < K; ++k) {
            uint x = x0 + 128u * k + 16u * lane; // this invocation's 16 texels
            uvec4 v = from16(src4[(y * w + x) / 16u]);
            uvec4 p[4];
            uint run = 0u;
            for (uint m = 0u; m < 4u; ++m) {
                uvec4 b = bytes(v[m]);
                p[m] = run + uvec4(b.x, b.x + b.y, b.x + b.y + b.z, b.x + b.y + b.z + b.w);
                run = p[m].w;
            }
            uint before = subgroupExclusiveAdd(run) + offsets1[y * strips + (x0 + 128u * k) / 32u];
            uint t = (y * w + x) / 4u;
            for (uint m = 0u; m < 4u; ++m) {
                col[4u * k + m] += p[m] + before;
                table1x4[t + m] = to16(col[4u * k + m]);
            }
        }
    }
}
