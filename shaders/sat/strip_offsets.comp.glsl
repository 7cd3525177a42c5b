#version 460
// Integer SAT, fast path, pass 1 of 2 (after the source bytes were copied to a buffer): one
// invocation per row sums each 32-texel strip of its row and stores the exclusive prefix of those
// sums, offsets[y * strips + s] = sum of texels of row y left of strip s. Sources are 8-bit: one
// byte (channels = 1) or four (RGBA8, channels = 4) per texel, rows tightly packed.
#extension GL_GOOGLE_include_directive : require
#include "strip_common.inc"

layout(set = 0, binding = 1) writeonly buffer Offsets1 { uint offsets1[]; };
layout(set = 0, binding = 2) writeonly buffer Offsets4 { uvec4 offsets4[]; };

void main() {
    int y = int(gl_GlobalInvocationID.x);
    if (y >= pc.height) return;
    uint out0 = uint(y * pc.strips);
    if (pc.channels == 1u) {
        uint row = uint(y * pc.width) / 4u, words = uint(pc.width) / 4u, acc = 0u;
        for (uint s = 0u; s < uint(pc.strips); ++s) {
            offsets1[out0 + s] = acc;
            uint end = min(words, (s + 1u) * 8u);
            for (uint w = s * 8u; w < end; ++w) {
                uvec4 b = bytes(src[row + w]);
                acc += b.x + b.y + b.z + b.w;
            }
        }
    } else {
        uint row = uint(y * pc.width);
        uvec4 acc = uvec4(0u);
        for (uint s = 0u; s < uint(pc.strips); ++s) {
            offsets4[out0 + s] = acc;
            uint end = min(uint(pc.width), (s + 1u) * 32u);
            for (uint x = s * 32u; x < end; ++x) acc += bytes(src[row + x]);
        }
    }
}
