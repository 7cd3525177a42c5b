#version 460
// SAT pass 2: one invocation per column (or per four columns, as a uvec4, for 1-channel tables
// with width % 4 == 0) adds the row prefix sums top to bottom: S(x, y) = sum_{y' <= y} R(x, y').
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

void main() {
    int x = int(gl_GlobalInvocationID.x);
    if (x >= pc.columns) return;
    uint stride = uint(pc.columns);
    if (pc.vectors != 0u) {
        if (pc.floatMode != 0u) {
            vec4 acc = vec4(0.0);
            for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
                acc += uintBitsToFloat(get4(i));
                put4(i, floatBitsToUint(acc));
            }
        } else {
            uvec4 acc = uvec4(0u);
            for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
                acc += get4(i);
                put4(i, acc);
            }
        }
    } else {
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
}
