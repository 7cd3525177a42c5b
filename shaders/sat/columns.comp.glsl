#version 460
// SAT pass 2: adds the row prefix sums top to bottom, S(x, y) = sum_{y' <= y} R(x, y'), per
// uvec4 column (4-channel tables, and 1-channel tables with width % 4 == 0, four columns in one)
// or per column (other 1-channel tables, one invocation per column).
layout(local_size_x = 8) in;

layout(set = 0, binding = 0) readonly buffer Rows4 { uvec4 rows4[]; };
layout(set = 0, binding = 1) readonly buffer Rows1 { uint rows1[]; };
layout(set = 0, binding = 2) writeonly buffer Table4 { uvec4 table4[]; };
layout(set = 0, binding = 3) writeonly buffer Table1 { uint table1[]; };
// Buffers over one binding's range: 32-bit words from pc.splitWord on (a row boundary) are in
// these (rows and table have the same layout).
layout(set = 0, binding = 4) readonly buffer Rows4Bottom { uvec4 rows4b[]; };
layout(set = 0, binding = 5) readonly buffer Rows1Bottom { uint rows1b[]; };
layout(set = 0, binding = 6) writeonly buffer Table4Bottom { uvec4 table4b[]; };
layout(set = 0, binding = 7) writeonly buffer Table1Bottom { uint table1b[]; };

layout(push_constant) uniform Params {
    int columns; // invocations: uvec4 or uint columns
    int height;
    uint vectors; // 1: rows4/table4 (stride `columns` uvec4s per row), 0: rows1/table1
    uint floatMode;
    uint splitWord; // ~0u: one binding
} pc;

uvec4 get4(uint i) { return i < pc.splitWord / 4u ? rows4[i] : rows4b[i - pc.splitWord / 4u]; }
uint get1(uint i) { return i < pc.splitWord ? rows1[i] : rows1b[i - pc.splitWord]; }
void put4(uint i, uvec4 v) {
    if (i < pc.splitWord / 4u)
        table4[i] = v;
    else
        table4b[i - pc.splitWord / 4u] = v;
}
void put1(uint i, uint v) {
    if (i < pc.splitWord)
        table1[i] = v;
    else
        table1b[i - pc.splitWord] = v;
}

// Vector tables: a workgroup owns K * 8 adjacent uvec4 columns (invocation i: columns i, i + 8,
// ...), so each row step reads and writes 128 * K contiguous bytes; one column per invocation
// (128 bytes per row step and workgroup) was ~3x slower on lavapipe.
const uint K = 32u; // sat_generator.cpp: kColumnGroups

void main() {
    uint stride = uint(pc.columns);
    if (pc.vectors != 0u) {
        uint x0 = gl_WorkGroupID.x * 8u * K + gl_LocalInvocationID.x;
        bool full = (gl_WorkGroupID.x + 1u) * 8u * K <= stride; // no column past the edge
        if (pc.floatMode != 0u) {
            vec4 acc[K];
            for (uint k = 0u; k < K; ++k) acc[k] = vec4(0.0);
            for (uint y = 0u, row = x0; y < uint(pc.height); ++y, row += stride)
                for (uint k = 0u; k < K; ++k)
                    if (full || x0 + 8u * k < stride) {
                        acc[k] += uintBitsToFloat(get4(row + 8u * k));
                        put4(row + 8u * k, floatBitsToUint(acc[k]));
                    }
        } else {
            uvec4 acc[K];
            for (uint k = 0u; k < K; ++k) acc[k] = uvec4(0u);
            for (uint y = 0u, row = x0; y < uint(pc.height); ++y, row += stride)
                for (uint k = 0u; k < K; ++k)
                    if (full || x0 + 8u * k < stride) {
                        acc[k] += get4(row + 8u * k);
                        put4(row + 8u * k, acc[k]);
                    }
        }
        return;
    }
    int x = int(gl_GlobalInvocationID.x);
    if (x >= pc.columns) return;
    if (pc.floatMode != 0u) {
        float acc = 0.0;
        for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
            acc += uintBitsToFloat(get1(i));
            put1(i, floatBitsToUint(acc));
        }
    } else {
        uint acc = 0u;
        for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
            acc += get1(i);
            put1(i, acc);
        }
    }
}
