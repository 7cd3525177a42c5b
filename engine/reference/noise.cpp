#include "engine/reference/noise.h"

#include "engine/reference/lattice_noise.h"

#include <cmath>

namespace texel::ref {
namespace {

uint32_t fmix32(uint32_t h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

// Perlin's grad(): the low four hash bits pick one of 12 edge directions (4 of them twice).
glm::dvec3 cornerGradient(uint32_t hash) {
    const uint32_t h = hash & 15u;
    const int uAxis = h < 8 ? 0 : 1;
    const int vAxis = h < 4 ? 1 : (h == 12 || h == 14 ? 0 : 2);
    glm::dvec3 g(0.0);
    g[uAxis] += (h & 1u) ? -1.0 : 1.0;
    g[vAxis] += (h & 2u) ? -1.0 : 1.0;
    return g;
}

NoiseSample noiseSample(const LatticeSample<3>& s) {
    return {s.value, s.gradient};
}

} // namespace

uint32_t latticeHash(int32_t x, int32_t y, int32_t z, uint32_t seed) {
    uint32_t h = fmix32(uint32_t(z) ^ fmix32(seed));
    h = fmix32(uint32_t(y) ^ h);
    return fmix32(uint32_t(x) ^ h);
}

// Perlin's corner term: dot(g_c, f - c), gradient g_c.
NoiseSample gradientNoise(glm::dvec3 p, uint32_t seed) {
    return noiseSample(latticeNoise<3>(p, seed, [](uint32_t hash, glm::dvec3 offset) {
        const glm::dvec3 g = cornerGradient(hash);
        return LatticeSample<3>{glm::dot(g, offset), g};
    }));
}

// Value noise's corner term: r_c, constant over the cell (gradient 0).
NoiseSample valueNoise(glm::dvec3 p, uint32_t seed) {
    return noiseSample(latticeNoise<3>(p, seed, [](uint32_t hash, glm::dvec3) {
        return LatticeSample<3>{double(hash >> 8) * (2.0 / 16777215.0) - 1.0, glm::dvec3(0.0)};
    }));
}

NoiseSample fbm(glm::dvec3 p, const FbmParams& params) {
    NoiseSample out;
    double amplitude = 1.0, frequency = 1.0;
    for (int i = 0; i < params.octaves; ++i) {
        const NoiseSample n = gradientNoise(p * frequency, params.seed + uint32_t(i));
        out.value += amplitude * n.value;
        out.gradient += amplitude * frequency * n.gradient;
        amplitude *= params.gain;
        frequency *= params.lacunarity;
    }
    return out;
}

NoiseSample turbulence(glm::dvec3 p, const FbmParams& params) {
    NoiseSample out;
    double amplitude = 1.0, frequency = 1.0;
    for (int i = 0; i < params.octaves; ++i) {
        const NoiseSample n = gradientNoise(p * frequency, params.seed + uint32_t(i));
        const double sign = n.value < 0.0 ? -1.0 : 1.0;
        out.value += amplitude * sign * n.value;
        out.gradient += amplitude * frequency * sign * n.gradient;
        amplitude *= params.gain;
        frequency *= params.lacunarity;
    }
    return out;
}

double fbmAmplitude(const FbmParams& params) {
    double sum = 0.0, amplitude = 1.0;
    for (int i = 0; i < params.octaves; ++i) {
        sum += amplitude;
        amplitude *= params.gain;
    }
    return sum;
}

} // namespace texel::ref
