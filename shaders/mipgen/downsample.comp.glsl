#version 460
// One mip level from the level above it (box, min or max), for every layer of a 2D / cube / 2D-array image
// (gl_GlobalInvocationID.z = layer). Filters:
//   0 box     — the lecture's square filter. Per axis, n source texels shrink to m = max(1, n/2):
//               n even: taps 2d, 2d+1 with weights 1/2, 1/2; n odd (n = 2m+1): taps 2d, 2d+1,
//               2d+2 with weights (m-d)/n, m/n, (d+1)/n, the area each source texel shares
//               with destination texel d (polyphase box; no texel dropped or counted twice);
//               n = 1: the texel itself.
//   2 min / 3 max — over the box filter's taps (conservative height-map bounds).
// (Lanczos is downsample_lanczos.comp.glsl: its tap arrays made this shader ~40x slower per
// workgroup on lavapipe even when not taken.)
// sRGB data arrives through a UNORM view: decoded here, filtered in linear light, re-encoded.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

// Read with texelFetch (lavapipe has no STORAGE_READ_WITHOUT_FORMAT); written without a format.
layout(set = 0, binding = 0) uniform sampler2DArray srcLevel;
layout(set = 0, binding = 1) uniform writeonly image2DArray dstLevel;

layout(push_constant) uniform Params {
    ivec2 srcSize;
    ivec2 dstSize;
    uint filterMode;
    uint srgb;
} pc;

// IEC 61966-2-1, piecewise (not a 2.2 gamma).
float toLinear(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }
float toSrgb(float l) { return l <= 0.0031308 ? l * 12.92 : 1.055 * pow(l, 1.0 / 2.4) - 0.055; }

vec4 load(int x, int y, int layer) {
    vec4 t = texelFetch(srcLevel, ivec3(x, y, layer), 0);
    if (pc.srgb != 0u) t.rgb = vec3(toLinear(t.r), toLinear(t.g), toLinear(t.b));
    return t;
}

// Box taps of destination index d on one axis: first source index and three weights.
void boxTaps(int d, int n, int m, out int first, out vec3 w) {
    first = min(2 * d, n - 1);
    if (n == 1) w = vec3(1.0, 0.0, 0.0);
    else if ((n & 1) == 0) w = vec3(0.5, 0.5, 0.0);
    else w = vec3(float(m - d), float(m), float(d + 1)) / float(n);
}

vec4 reduce(vec4 acc, vec4 t, float w) {
    if (w <= 0.0) return acc;
    return pc.filterMode == 2u ? min(acc, t) : pc.filterMode == 3u ? max(acc, t) : acc + w * t;
}

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.dstSize.y) return;
    vec4 result;
    if (pc.filterMode == 0u && (pc.srcSize.x & 1) == 0 && (pc.srcSize.y & 1) == 0) {
        // Both axes even: the plain 2x2 average (most levels of most textures).
        ivec2 s = 2 * p.xy;
        result = 0.25 * (load(s.x, s.y, p.z) + load(s.x + 1, s.y, p.z) + load(s.x, s.y + 1, p.z) +
                         load(s.x + 1, s.y + 1, p.z));
    } else {
        int fx, fy;
        vec3 wx, wy;
        boxTaps(p.x, pc.srcSize.x, pc.dstSize.x, fx, wx);
        boxTaps(p.y, pc.srcSize.y, pc.dstSize.y, fy, wy);
        // Unrolled 3x3 (zero weights skipped); min/max start from the first tap.
        result = pc.filterMode == 0u ? vec4(0.0) : load(fx, fy, p.z);
        for (int j = 0; j < 3; ++j) {
            float w = j == 0 ? wy.x : j == 1 ? wy.y : wy.z;
            if (w <= 0.0) continue;
            int y = fy + j;
            result = reduce(result, load(fx, y, p.z), w * wx.x);
            if (wx.y > 0.0) result = reduce(result, load(fx + 1, y, p.z), w * wx.y);
            if (wx.z > 0.0) result = reduce(result, load(fx + 2, y, p.z), w * wx.z);
        }
    }
    if (pc.srgb != 0u) {
        vec3 l = clamp(result.rgb, 0.0, 1.0);
        result.rgb = vec3(toSrgb(l.r), toSrgb(l.g), toSrgb(l.b));
    }
    imageStore(dstLevel, p, result);
}
