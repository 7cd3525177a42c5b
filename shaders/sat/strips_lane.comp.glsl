#version 460
// Integer SAT, strip path for R8 with width % 32 == 0: each invocation owns one 32-texel
// strip and walks down it alone (no subgroup scan): per row, two uvec4 loads of its 32 bytes,
// the strip's offset from pass 1 plus a running sum across the strip give the row prefix, a
// running sum per column gives S(x, y); eight uvec4 stores. A workgroup's adjacent strips make
// each row step touch contiguous bytes. (llvmpipe runs a storage-buffer access as a loop over
// the 8 lanes, so the fewer and wider the accesses per texel, the faster.)
#extension GL_GOOGLE_include_directive : require
#define SOURCE_UVEC4
#include "strip_common.inc"

layout(set = 0, binding = 1) readonly buffer Offsets1 { uint offsets1[]; };
layout(set = 0, binding = 2) writeonly buffer Table1 { uvec4 table1x4[]; };

void main() {
    uint strip = gl_GlobalInvocationID.x;
    if (strip >= uint(pc.strips)) return; // the last workgroup may be partial
    uint words = uint(pc.width) / 4u, strips = uint(pc.strips);
    uvec4 column[8];
    for (uint k = 0u; k < 8u; ++k) column[k] = uvec4(0u);
    for (uint y = 0u; y < uint(pc.height); ++y) {
        uint run = offsets1[y * strips + strip];
        uint q = (y * words) / 4u + strip * 2u; // uvec4 of 16 source bytes
        uint t = y * words + strip * 8u;        // uvec4 of 4 table entries
        for (uint j = 0u; j < 2u; ++j) {
            uvec4 v = from16(src4[q + j]);
            for (uint m = 0u; m < 4u; ++m) {
                uvec4 b = bytes(v[m]);
                uvec4 prefix = run + uvec4(b.x, b.x + b.y, b.x + b.y + b.z, b.x + b.y + b.z + b.w);
                run = prefix.w;
                column[4u * j + m] += prefix;
                table1x4[t + 4u * j + m] = column[4u * j + m];
            }
        }
    }
}
