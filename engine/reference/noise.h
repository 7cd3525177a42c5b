#pragma once
// CPU reference of texel's noise (GPU: shaders/common/noise.glsl), in double precision, for the
// conformance tests. Written separately from the shader: the corner sum below is the explicit
// form of what the shader computes as nested interpolations.
//   gradient noise: Perlin's improved noise (SIGGRAPH 2002): at each lattice corner c of the
//     cell holding p a gradient g_c from Perlin's 16-entry set (the 12 cube edges, 4 repeated),
//     n(p) = sum_c W_c(f) dot(g_c, f - c), f = p - floor(p), W_c = prod_axis (c_a ? s(f_a) :
//     1 - s(f_a)), s(t) = 6t^5 - 15t^4 + 10t^3; its gradient is analytic (product rule).
//     Perlin picks g_c through a permutation table; texel hashes (corner, seed) instead
//     (latticeHash), so a seed needs no table upload and any 32-bit seed gives its own field.
//   fBm: sum_{i<octaves} gain^i n(lacunarity^i p) with seed + i per octave.
//   turbulence: sum_{i<octaves} gain^i |n(lacunarity^i p)| (Perlin 1985).
#include <glm/glm.hpp>

#include <cstdint>

namespace texel::ref {

// The value and the gradient d/dp of a noise at a point.
struct NoiseSample {
    double value = 0.0;
    glm::dvec3 gradient{0.0};
};

struct FbmParams {
    int octaves = 4;
    double lacunarity = 2.0, gain = 0.5;
    uint32_t seed = 0;
};

// The lattice hash: three rounds of murmur3's 32-bit finalizer (fmix32) over z, y, x and the
// seed. The shader computes the same bits (unsigned 32-bit arithmetic is exact on both).
uint32_t latticeHash(int32_t x, int32_t y, int32_t z, uint32_t seed);

NoiseSample gradientNoise(glm::dvec3 p, uint32_t seed);
// Value noise: v(p) = sum_c W_c(f) r_c, r_c = (latticeHash(c, seed) >> 8) * 2 / (2^24 - 1) - 1 a
// random value in [-1, 1] at each corner, W_c as above; its gradient analytic (sum r_c dW_c).
NoiseSample valueNoise(glm::dvec3 p, uint32_t seed);
NoiseSample fbm(glm::dvec3 p, const FbmParams& params);
// Not differentiable where a term is 0; the gradient there is that of the other terms.
NoiseSample turbulence(glm::dvec3 p, const FbmParams& params);
// sum_{i<octaves} gain^i: the bound of |fBm| / max|n| and of turbulence.
double fbmAmplitude(const FbmParams& params);

} // namespace texel::ref
