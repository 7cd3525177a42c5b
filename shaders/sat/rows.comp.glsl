#version 460
// SAT pass 1: one invocation per row scans it left to right (O(n) work in all).
// Integer mode: 8-bit texels as integers 0..255, summed in uint32 (exact to 4096^2: 255 * 4096^2
// < 2^32). Float mode: texel minus the image mean (Hensley et al. 2005), summed in float32.
// channels = 4: one uvec4 per texel; channels = 1: one uint per texel, stored as uvec4 of four
// neighbours when width % 4 == 0 (lavapipe accesses storage buffers per scalar otherwise).
layout(local_size_x = 8) in;

layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1) writeonly buffer Rows4 { uvec4 rows4[]; };
layout(set = 0, binding = 2) writeonly buffer Rows1 { uint rows1[]; };
layout(set = 0, binding = 3) readonly buffer Mean { vec4 mean; };
// Tables over one binding's range: 32-bit words from pc.splitWord on (a row boundary) go here.
layout(set = 0, binding = 4) writeonly buffer Rows4Bottom { uvec4 rows4b[]; };
layout(set = 0, binding = 5) writeonly buffer Rows1Bottom { uint rows1b[]; };

layout(push_constant) uniform Params {
    int width;
    int height;
    uint channels; // 1 or 4
    uint floatMode;
    uint splitWord; // ~0u: one binding
} pc;

void put4(uint i, uvec4 v) { // i in uvec4s
    if (i < pc.splitWord / 4u)
        rows4[i] = v;
    else
        rows4b[i - pc.splitWord / 4u] = v;
}
void put1(uint i, uint v) {
    if (i < pc.splitWord)
        rows1[i] = v;
    else
        rows1b[i - pc.splitWord] = v;
}

uvec4 value(int x, int y) {
    vec4 t = texelFetch(source, ivec2(x, y), 0);
    if (pc.floatMode != 0u) return floatBitsToUint(t - mean);
    return uvec4(round(t * 255.0));
}

uvec4 add(uvec4 a, uvec4 b) {
    return pc.floatMode != 0u ? floatBitsToUint(uintBitsToFloat(a) + uintBitsToFloat(b)) : a + b;
}

void main() {
    int y = int(gl_GlobalInvocationID.x);
    if (y >= pc.height) return;
    uint row = uint(y) * uint(pc.width);
    uvec4 acc = pc.floatMode != 0u ? floatBitsToUint(vec4(0.0)) : uvec4(0u);
    if (pc.channels == 4u) {
        for (int x = 0; x < pc.width; ++x) {
            acc = add(acc, value(x, y));
            put4(row + uint(x), acc);
        }
    } else if ((pc.width & 3) == 0) {
        for (int x = 0; x < pc.width; x += 4) {
            uvec4 v;
            for (int i = 0; i < 4; ++i) {
                acc = add(acc, value(x + i, y));
                v[i] = acc.x;
            }
            put4((row + uint(x)) / 4u, v);
        }
    } else {
        for (int x = 0; x < pc.width; ++x) {
            acc = add(acc, value(x, y));
            put1(row + uint(x), acc.x);
        }
    }
}
