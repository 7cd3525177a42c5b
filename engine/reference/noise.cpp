#include "engine/reference/noise.h"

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

double fade(double t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}
double fadeDerivative(double t) {
    return 30.0 * t * t * (t * (t - 2.0) + 1.0);
}

} // namespace

uint32_t latticeHash(int32_t x, int32_t y, int32_t z, uint32_t seed) {
    uint32_t h = fmix32(uint32_t(z) ^ fmix32(seed));
    h = fmix32(uint32_t(y) ^ h);
    return fmix32(uint32_t(x) ^ h);
}

NoiseSample gradientNoise(glm::dvec3 p, uint32_t seed) {
    const glm::dvec3 cell = glm::floor(p), f = p - cell;
    const glm::dvec3 s(fade(f.x), fade(f.y), fade(f.z));
    const glm::dvec3 ds(fadeDerivative(f.x), fadeDerivative(f.y), fadeDerivative(f.z));
    NoiseSample out;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::ivec3 c(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const glm::dvec3 g = cornerGradient(
            latticeHash(int32_t(cell.x) + c.x, int32_t(cell.y) + c.y, int32_t(cell.z) + c.z, seed));
        const double a = glm::dot(g, f - glm::dvec3(c));
        // W = w0 w1 w2 with w_i = s_i or 1 - s_i; dW/df_i = +-ds_i times the other two.
        glm::dvec3 w, dw;
        for (int i = 0; i < 3; ++i) {
            w[i] = c[i] ? s[i] : 1.0 - s[i];
            dw[i] = c[i] ? ds[i] : -ds[i];
        }
        const double weight = w.x * w.y * w.z;
        const glm::dvec3 dWeight(dw.x * w.y * w.z, w.x * dw.y * w.z, w.x * w.y * dw.z);
        out.value += weight * a;
        out.gradient += weight * g + a * dWeight;
    }
    return out;
}

NoiseSample valueNoise(glm::dvec3 p, uint32_t seed) {
    const glm::dvec3 cell = glm::floor(p), f = p - cell;
    const glm::dvec3 s(fade(f.x), fade(f.y), fade(f.z));
    const glm::dvec3 ds(fadeDerivative(f.x), fadeDerivative(f.y), fadeDerivative(f.z));
    NoiseSample out;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::ivec3 c(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const uint32_t hash =
            latticeHash(int32_t(cell.x) + c.x, int32_t(cell.y) + c.y, int32_t(cell.z) + c.z, seed);
        const double r = double(hash >> 8) * (2.0 / 16777215.0) - 1.0;
        glm::dvec3 w, dw;
        for (int i = 0; i < 3; ++i) {
            w[i] = c[i] ? s[i] : 1.0 - s[i];
            dw[i] = c[i] ? ds[i] : -ds[i];
        }
        out.value += w.x * w.y * w.z * r;
        out.gradient += r * glm::dvec3(dw.x * w.y * w.z, w.x * dw.y * w.z, w.x * w.y * dw.z);
    }
    return out;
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
