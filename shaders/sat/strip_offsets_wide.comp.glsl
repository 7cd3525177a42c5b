#version 460
// Integer SAT, strip path, pass 1 of 2, for rows of whole uvec4s (R8: width % 16 == 0, RGBA8:
// width % 4 == 0): as strip_offsets.comp.glsl, but each row is read 16 bytes at a time (R8: two
// uvec4s per 32-texel strip, RGBA8: eight), a quarter of the storage-buffer loads.
// Built as the variants strip_offsets_wide_32 and strip_offsets_wide_64 (ACCESS_64: 16-byte
// elements as u64vec2, two 64-bit loads instead of four 32-bit ones, for devices with shaderInt64).
#extension GL_GOOGLE_include_directive : require
#define SOURCE_UVEC4
#include "strip_common.inc"

layout(set = 0, binding = 1) writeonly buffer Offsets1 { uint offsets1[]; };
layout(set = 0, binding = 2) writeonly buffer Offsets4 { VEC16 offsets4[]; };

void main() {
    uint y = gl_GlobalInvocationID.x;
    if (y >= uint(pc.height)) return;
    uint out0 = y * uint(pc.strips), strips = uint(pc.strips);
    if (pc.channels == 1u) {
        uint perRow = uint(pc.width) / 16u, row = y * perRow, acc = 0u;
        for (uint s = 0u; s < strips; ++s) {
            offsets1[out0 + s] = acc;
            uint end = min(perRow, 2u * s + 2u);
            for (uint q = 2u * s; q < end; ++q) {
                uvec4 v = from16(src4[row + q]);
                uvec4 b = bytes(v.x) + bytes(v.y) + bytes(v.z) + bytes(v.w);
                acc += b.x + b.y + b.z + b.w;
            }
        }
    } else {
        uint perRow = uint(pc.width) / 4u, row = y * perRow;
        uvec4 acc = uvec4(0u);
        for (uint s = 0u; s < strips; ++s) {
            offsets4[out0 + s] = to16(acc);
            uint end = min(perRow, 8u * s + 8u);
            for (uint q = 8u * s; q < end; ++q) {
                uvec4 v = from16(src4[row + q]);
                acc += bytes(v.x) + bytes(v.y) + bytes(v.z) + bytes(v.w);
            }
        }
    }
}
