#version 460
// One mip level from the level above it by a Lanczos-windowed sinc (a = 2) stretched by the
// size ratio n/m, clamp to edge; every layer (gl_GlobalInvocationID.z = layer). Sharper than the
// box and less aliased; its negative lobes can overshoot (UNORM/sRGB results are clamped).
// sRGB data arrives through a UNORM view: decoded here, filtered in linear light, re-encoded.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

// Read with texelFetch (lavapipe has no STORAGE_READ_WITHOUT_FORMAT); written without a format.
layout(set = 0, binding = 0) uniform sampler2DArray srcLevel;
layout(set = 0, binding = 1) uniform writeonly image2DArray dstLevel;

layout(push_constant) uniform Params {
    ivec2 srcSize;
    ivec2 dstSize;
    uint filterMode; // unused here (1)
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

const float PI = 3.14159265358979;
float lanczos2(float x) {
    x = abs(x);
    if (x < 1e-6) return 1.0;
    if (x >= 2.0) return 0.0;
    float px = PI * x;
    return 2.0 * sin(px) * sin(px * 0.5) / (px * px);
}

const int MAX_TAPS = 10;
// Lanczos taps on one axis: destination centre c = (d + 0.5) n / m in source texels, kernel
// stretched by s = n / m, source texel j (centre j + 0.5) weighted L((j + 0.5 - c) / s).
int lanczosTaps(int d, int n, int m, out int first, out float w[MAX_TAPS]) {
    float s = float(n) / float(m), c = (float(d) + 0.5) * s, r = 2.0 * s;
    first = int(ceil(c - r - 0.5));
    int last = int(floor(c + r - 0.5));
    int count = min(last - first + 1, MAX_TAPS);
    float sum = 0.0;
    for (int i = 0; i < MAX_TAPS; ++i) {
        w[i] = i < count ? lanczos2((float(first + i) + 0.5 - c) / s) : 0.0;
        sum += w[i];
    }
    for (int i = 0; i < MAX_TAPS; ++i) w[i] /= sum;
    return count;
}

void main() {
    ivec3 p = ivec3(gl_GlobalInvocationID);
    if (p.x >= pc.dstSize.x || p.y >= pc.dstSize.y) return;
    vec4 result = vec4(0.0);
    int fx, fy;
    float wx[MAX_TAPS], wy[MAX_TAPS];
    int nx = lanczosTaps(p.x, pc.srcSize.x, pc.dstSize.x, fx, wx);
    int ny = lanczosTaps(p.y, pc.srcSize.y, pc.dstSize.y, fy, wy);
    for (int j = 0; j < ny; ++j) {
        int y = clamp(fy + j, 0, pc.srcSize.y - 1);
        vec4 row = vec4(0.0);
        for (int i = 0; i < nx; ++i) row += wx[i] * load(clamp(fx + i, 0, pc.srcSize.x - 1), y, p.z);
        result += wy[j] * row;
    }
    if (pc.srgb != 0u) {
        vec3 l = clamp(result.rgb, 0.0, 1.0);
        result.rgb = vec3(toSrgb(l.r), toSrgb(l.g), toSrgb(l.b));
    }
    imageStore(dstLevel, p, result);
}
