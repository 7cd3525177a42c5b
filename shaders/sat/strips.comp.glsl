#version 460
// Integer SAT, fast path, pass 2 of 2: a workgroup of 8 invocations (one subgroup on lavapipe,
// whose subgroup size is 8) owns a 32-texel strip, 4 texels per invocation, and walks down it.
// Per row: the invocation's 4 texels, their prefix, the subgroup's exclusive scan of the
// invocations' sums (no shared memory, no barrier) and the strip's offset from pass 1 give the
// row prefix R(x, y); a running sum per column gives S(x, y) = sum_{y' <= y} R(x, y'). Each
// table entry is written once. Channels = 1: one uvec4 store per row and invocation.
#extension GL_GOOGLE_include_directive : require
#include "strip_common.inc"

layout(set = 0, binding = 1) readonly buffer Offsets1 { uint offsets1[]; };
layout(set = 0, binding = 2) readonly buffer Offsets4 { uvec4 offsets4[]; };
layout(set = 0, binding = 3) writeonly buffer Table1 { uvec4 table1x4[]; }; // 1 channel: 4 texels
layout(set = 0, binding = 4) writeonly buffer Table4 { uvec4 table4[]; };   // 4 channels: 1 texel
layout(set = 0, binding = 5) writeonly buffer Table4Bottom { uvec4 bottom4[]; }; // rows >= split

// 4 channels: entry i (row-major texel index) of the table, split at row pc.splitRow over two
// bindings (a 4096^2 table is more than maxStorageBufferRange allows one binding).
void store4(uint i, uvec4 v) {
    uint first = uint(pc.splitRow) * uint(pc.width);
    if (i < first)
        table4[i] = v;
    else
        bottom4[i - first] = v;
}

void main() {
    uint strip = gl_WorkGroupID.x;
    uint x0 = strip * 32u + gl_LocalInvocationID.x * 4u; // first of this invocation's 4 texels
    bool inside = x0 < uint(pc.width);
    // Masked loads and stores cost ~40 % more on llvmpipe: strips wholly inside the image (all
    // but the last, if any) take a copy of the loop without the bounds tests.
    bool full = (strip + 1u) * 32u <= uint(pc.width);
    if (pc.channels == 1u && full) {
        uvec4 column = uvec4(0u);
        for (uint y = 0u; y < uint(pc.height); ++y) {
            uint i = (y * uint(pc.width) + x0) / 4u;
            uvec4 b = bytes(src[i]);
            uvec4 prefix = uvec4(b.x, b.x + b.y, b.x + b.y + b.z, b.x + b.y + b.z + b.w);
            uint before = subgroupExclusiveAdd(prefix.w) + offsets1[y * uint(pc.strips) + strip];
            column += prefix + before;
            table1x4[i] = column;
        }
    } else if (pc.channels == 1u) {
        uvec4 column = uvec4(0u);
        for (uint y = 0u; y < uint(pc.height); ++y) {
            uint i = (y * uint(pc.width) + x0) / 4u;
            uvec4 b = inside ? bytes(src[i]) : uvec4(0u);
            uvec4 prefix = uvec4(b.x, b.x + b.y, b.x + b.y + b.z, b.x + b.y + b.z + b.w);
            uint before = subgroupExclusiveAdd(prefix.w) + offsets1[y * uint(pc.strips) + strip];
            column += prefix + before;
            if (inside) table1x4[i] = column;
        }
    } else if (full) {
        uvec4 c0 = uvec4(0u), c1 = uvec4(0u), c2 = uvec4(0u), c3 = uvec4(0u);
        uint w = uint(pc.width);
        for (uint y = 0u; y < uint(pc.height); ++y) {
            uint i = y * w + x0;
            uvec4 t0 = bytes(src[i]), t1 = bytes(src[i + 1u]), t2 = bytes(src[i + 2u]), t3 = bytes(src[i + 3u]);
            t1 += t0;
            t2 += t1;
            t3 += t2;
            uvec4 before = subgroupExclusiveAdd(t3) + offsets4[y * uint(pc.strips) + strip];
            c0 += t0 + before;
            c1 += t1 + before;
            c2 += t2 + before;
            c3 += t3 + before;
            store4(i, c0);
            store4(i + 1u, c1);
            store4(i + 2u, c2);
            store4(i + 3u, c3);
        }
    } else {
        uvec4 c0 = uvec4(0u), c1 = uvec4(0u), c2 = uvec4(0u), c3 = uvec4(0u);
        uint w = uint(pc.width);
        for (uint y = 0u; y < uint(pc.height); ++y) {
            uint i = y * w + x0;
            uvec4 t0 = (x0 < w ? bytes(src[i]) : uvec4(0u)), t1 = (x0 + 1u < w ? bytes(src[i + 1u]) : uvec4(0u)), t2 = (x0 + 2u < w ? bytes(src[i + 2u]) : uvec4(0u)), t3 = (x0 + 3u < w ? bytes(src[i + 3u]) : uvec4(0u));
            t1 += t0;
            t2 += t1;
            t3 += t2;
            uvec4 before = subgroupExclusiveAdd(t3) + offsets4[y * uint(pc.strips) + strip];
            c0 += t0 + before;
            c1 += t1 + before;
            c2 += t2 + before;
            c3 += t3 + before;
            if (x0 < w) store4(i, c0);
            if (x0 + 1u < w) store4(i + 1u, c1);
            if (x0 + 2u < w) store4(i + 2u, c2);
            if (x0 + 3u < w) store4(i + 3u, c3);
        }
    }
}
