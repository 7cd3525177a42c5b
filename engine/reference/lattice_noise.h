#pragma once
// The lattice walk shared by the CPU noises (noise.h's gradient and value noise, N = 3;
// noise2d.h's 2D gradient noise, N = 2), in the explicit corner-sum form: at each of the 2^N
// corners c of the unit cell holding p, the corner's term a_c and its gradient, from
// corner(hash of c, f - c), weighted by W_c(f) = prod_k (c_k ? s(f_k) : 1 - s(f_k)),
// s(t) = 6t^5 - 15t^4 + 10t^3 (Perlin 2002); the gradient by the product rule,
// sum_c W_c da_c + a_c dW_c. The GPU computes the same sum as nested interpolations
// (shaders/common/noise.glsl, latticeNoise and latticeFace).
#include "engine/reference/noise.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace texel::ref {

// The value and gradient of an N-dimensional lattice noise.
template <int N> struct LatticeSample {
    double value = 0.0;
    glm::vec<N, double> gradient{0.0};
};

inline double latticeFade(double t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}
inline double latticeFadeDerivative(double t) {
    return 30.0 * t * t * (t * (t - 2.0) + 1.0);
}

// A corner's hash: noise.h's latticeHash, a 2D corner at z = 0.
inline uint32_t latticeCornerHash(glm::ivec3 c, uint32_t seed) {
    return latticeHash(c.x, c.y, c.z, seed);
}
inline uint32_t latticeCornerHash(glm::ivec2 c, uint32_t seed) {
    return latticeHash(c.x, c.y, 0, seed);
}

// `corner(hash, offset)` returns the LatticeSample<N> of a corner's term at offset f - c.
template <int N, class Corner>
LatticeSample<N> latticeNoise(glm::vec<N, double> p, uint32_t seed, Corner corner) {
    using Vec = glm::vec<N, double>;
    const Vec cell = glm::floor(p), f = p - cell;
    Vec s, ds;
    for (int k = 0; k < N; ++k) {
        s[k] = latticeFade(f[k]);
        ds[k] = latticeFadeDerivative(f[k]);
    }
    LatticeSample<N> out;
    for (int i = 0; i < (1 << N); ++i) {
        glm::vec<N, int32_t> c;
        for (int k = 0; k < N; ++k)
            c[k] = (i >> k) & 1;
        const LatticeSample<N> a =
            corner(latticeCornerHash(glm::vec<N, int32_t>(cell) + c, seed), f - Vec(c));
        // W = prod_k w_k with w_k = s_k or 1 - s_k; dW/df_k = +-ds_k times the other w_j.
        double weight = 1.0;
        Vec dWeight(1.0);
        for (int k = 0; k < N; ++k) {
            const double w = c[k] ? s[k] : 1.0 - s[k], dw = c[k] ? ds[k] : -ds[k];
            weight *= w;
            for (int j = 0; j < N; ++j)
                dWeight[j] *= j == k ? dw : w;
        }
        out.value += weight * a.value;
        out.gradient += weight * a.gradient + a.value * dWeight;
    }
    return out;
}

} // namespace texel::ref
