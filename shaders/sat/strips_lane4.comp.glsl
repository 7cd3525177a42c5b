#version 460
// Integer SAT, strip path for RGBA8 with width % 32 == 0: as strips_lane.comp.glsl, one
// invocation per 32-texel strip, no subgroup scan; per row eight uvec4 loads (4 texels each) and
// 32 uvec4 stores. A 4096^2 table (256 MB) is more than one storage-buffer binding may cover
// (maxStorageBufferRange, 128 MB on lavapipe): rows from pc.splitRow on go to a second binding.
// Built as the variants strips_lane4_32 and strips_lane4_64 (ACCESS_64: 16-byte elements as
// u64vec2, two 64-bit accesses instead of four 32-bit ones, for devices with shaderInt64; same
// table layout).
#extension GL_GOOGLE_include_directive : require
#define SOURCE_UVEC4
#include "strip_common.inc"

layout(set = 0, binding = 1) readonly buffer Offsets4 { VEC16 offsets4[]; };
layout(set = 0, binding = 2) writeonly buffer TableTop { VEC16 top[]; };       // rows < split
layout(set = 0, binding = 3) writeonly buffer TableBottom { VEC16 bottom[]; }; // the rest

// Row y of the strip into TABLE, whose first row is row0.
#define ROW_STEP(TABLE, row0)                                                                   \
    {                                                                                           \
        uvec4 run = from16(offsets4[y * strips + strip]);                                       \
        uint i = y * w + strip * 32u, o = (y - row0) * w + strip * 32u;                         \
        for (uint j = 0u; j < 8u; ++j) {                                                        \
            uvec4 v = from16(src4[i / 4u + j]);                                                 \
            for (uint m = 0u; m < 4u; ++m) {                                                    \
                run += bytes(v[m]);                                                             \
                c[4u * j + m] += run;                                                           \
                TABLE[o + 4u * j + m] = to16(c[4u * j + m]);                                    \
            }                                                                                   \
        }                                                                                       \
    }

void main() {
    uint strip = gl_GlobalInvocationID.x;
    if (strip >= uint(pc.strips)) return; // the last workgroup may be partial
    uint w = uint(pc.width), strips = uint(pc.strips), split = uint(pc.splitRow);
    uvec4 c[32];
    for (uint k = 0u; k < 32u; ++k) c[k] = uvec4(0u);
    for (uint y = 0u; y < split; ++y) ROW_STEP(top, 0u)
    for (uint y = split; y < uint(pc.height); ++y) ROW_STEP(bottom, split)
}
