#version 460
// Spectral synthesis of a 1/f^beta field (passes/procedural/spectral_field.h), step 1: the
// spectrum F(k) = |f|^(-beta/2) e^(i phi(k)) of an n x n field, f = k's signed frequency in
// cycles per image (k >= n/2 wraps to k - n), F(0) = 0 (no mean), phi(k) a deterministic random
// phase from the seed (an integer hash of k and the seed: the same field on every run). A
// constant amplitude with random phases gives the power spectrum |F|^2 = 1/f^beta exactly, up
// to the real part's mixing of k and -k (spectral_field.comp.glsl).
layout(local_size_x = 8, local_size_y = 8) in;

layout(push_constant) uniform Params {
    uint n;
    uint seed;
    float beta;
} params;

layout(std430, set = 0, binding = 0) writeonly buffer Spectrum { vec2 spectrum[]; };

// Wellons' lowbias32 integer hash.
uint hash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// A volume (spectral3d) is dispatched n deep, invocation z its k.z; a 2D field one deep (k.z = 0:
// the same index, frequency and phase as before volumes existed).
void main() {
    uvec3 k = gl_GlobalInvocationID.xyz;
    uint n = params.n;
    if (k.x >= n || k.y >= n) return;
    vec3 f = vec3(k);
    if (k.x >= n / 2) f.x -= float(n);
    if (k.y >= n / 2) f.y -= float(n);
    if (k.z >= n / 2) f.z -= float(n);
    float f2 = dot(f, f);
    // |F|^2 = |f|^-beta in any dimension: a 2D slice's or a 3D volume's radial power falls as
    // 1/f^beta.
    float amplitude = f2 > 0.0 ? pow(f2, -0.25 * params.beta) : 0.0;
    uint index = (k.z * n + k.y) * n + k.x;
    uint h = hash(index + hash(params.seed * 0x9e3779b9u + 1u));
    float phase = 6.28318530718 * float(h) * (1.0 / 4294967296.0);
    spectrum[index] = amplitude * vec2(cos(phase), sin(phase));
}
