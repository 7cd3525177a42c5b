#version 460
// SAT pass 2: one invocation per column (or per four columns, as a uvec4, for 1-channel tables
// with width % 4 == 0) adds the row prefix sums top to bottom: S(x, y) = sum_{y' <= y} R(x, y').
layout(local_size_x = 8) in;

layout(set = 0, binding = 0) readonly buffer Rows4 { uvec4 rows4[]; };
layout(set = 0, binding = 1) readonly buffer Rows1 { uint rows1[]; };
layout(set = 0, binding = 2) writeonly buffer Table4 { uvec4 table4[]; };
layout(set = 0, binding = 3) writeonly buffer Table1 { uint table1[]; };

layout(push_constant) uniform Params {
    int columns; // invocations: uvec4 or uint columns
    int height;
    uint vectors; // 1: rows4/table4 (stride `columns` uvec4s per row), 0: rows1/table1
    uint floatMode;
} pc;

void main() {
    int x = int(gl_GlobalInvocationID.x);
    if (x >= pc.columns) return;
    uint stride = uint(pc.columns);
    if (pc.vectors != 0u) {
        if (pc.floatMode != 0u) {
            vec4 acc = vec4(0.0);
            for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
                acc += uintBitsToFloat(rows4[i]);
                table4[i] = floatBitsToUint(acc);
            }
        } else {
            uvec4 acc = uvec4(0u);
            for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
                acc += rows4[i];
                table4[i] = acc;
            }
        }
    } else {
        if (pc.floatMode != 0u) {
            float acc = 0.0;
            for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
                acc += uintBitsToFloat(rows1[i]);
                table1[i] = floatBitsToUint(acc);
            }
        } else {
            uint acc = 0u;
            for (uint y = 0u, i = uint(x); y < uint(pc.height); ++y, i += stride) {
                acc += rows1[i];
                table1[i] = acc;
            }
        }
    }
}
