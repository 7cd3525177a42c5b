// Gradient noise for the solid textures (CPU reference: engine/reference/noise.h, which states
// the formulas): Perlin's improved noise (2002) with its analytic gradient, fBm and turbulence.
// Perlin's permutation table is replaced by an integer hash of (lattice corner, seed): unsigned
// 32-bit arithmetic is exact, so the GPU picks the very gradients the CPU does, and a seed needs
// no table. Each function returns vec4(value, d value / dp).
#ifndef TEXEL_NOISE_GLSL
#define TEXEL_NOISE_GLSL

uint noiseFmix32(uint h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

uint latticeHash(ivec3 c, uint seed) {
    uint h = noiseFmix32(uint(c.z) ^ noiseFmix32(seed));
    h = noiseFmix32(uint(c.y) ^ h);
    return noiseFmix32(uint(c.x) ^ h);
}

// Perlin's 16 gradients: the 12 cube edges, (1,1,0), (-1,1,0), (0,-1,1), (0,-1,-1) twice.
const vec3 kNoiseGradients[16] = vec3[16](
    vec3(1, 1, 0), vec3(-1, 1, 0), vec3(1, -1, 0), vec3(-1, -1, 0),
    vec3(1, 0, 1), vec3(-1, 0, 1), vec3(1, 0, -1), vec3(-1, 0, -1),
    vec3(0, 1, 1), vec3(0, -1, 1), vec3(0, 1, -1), vec3(0, -1, -1),
    vec3(1, 1, 0), vec3(0, -1, 1), vec3(-1, 1, 0), vec3(0, -1, -1));

// A corner's gradient and its linear term dot(g, f - c).
vec4 noiseCorner(ivec3 cell, ivec3 c, vec3 f, uint seed) {
    vec3 g = kNoiseGradients[latticeHash(cell + c, seed) & 15u];
    return vec4(dot(g, f - vec3(c)), g);
}

// Interpolates two (value, gradient) corners along `axis` by the fade s with derivative ds.
vec4 noiseLerp(vec4 a, vec4 b, float s, float ds, int axis) {
    vec4 r = mix(a, b, s);
    r[1 + axis] += (b.x - a.x) * ds;
    return r;
}

// Improved noise at p: vec4(n, dn/dp).
vec4 gradientNoise(vec3 p, uint seed) {
    vec3 cellF = floor(p);
    ivec3 cell = ivec3(cellF);
    vec3 f = p - cellF;
    vec3 s = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    vec3 ds = 30.0 * f * f * (f * (f - 2.0) + 1.0);
    vec4 x00 = noiseLerp(noiseCorner(cell, ivec3(0, 0, 0), f, seed),
                         noiseCorner(cell, ivec3(1, 0, 0), f, seed), s.x, ds.x, 0);
    vec4 x10 = noiseLerp(noiseCorner(cell, ivec3(0, 1, 0), f, seed),
                         noiseCorner(cell, ivec3(1, 1, 0), f, seed), s.x, ds.x, 0);
    vec4 x01 = noiseLerp(noiseCorner(cell, ivec3(0, 0, 1), f, seed),
                         noiseCorner(cell, ivec3(1, 0, 1), f, seed), s.x, ds.x, 0);
    vec4 x11 = noiseLerp(noiseCorner(cell, ivec3(0, 1, 1), f, seed),
                         noiseCorner(cell, ivec3(1, 1, 1), f, seed), s.x, ds.x, 0);
    vec4 y0 = noiseLerp(x00, x10, s.y, ds.y, 1);
    vec4 y1 = noiseLerp(x01, x11, s.y, ds.y, 1);
    return noiseLerp(y0, y1, s.z, ds.z, 2);
}

// sum_{i<octaves} gain^i n(lacunarity^i p), octave i with seed + i.
vec4 fbmNoise(vec3 p, int octaves, float lacunarity, float gain, uint seed) {
    vec4 sum = vec4(0.0);
    float amplitude = 1.0, frequency = 1.0;
    for (int i = 0; i < octaves; ++i) {
        vec4 n = gradientNoise(p * frequency, seed + uint(i));
        sum += amplitude * vec4(n.x, frequency * n.yzw);
        amplitude *= gain;
        frequency *= lacunarity;
    }
    return sum;
}

// sum_{i<octaves} gain^i |n(lacunarity^i p)|.
vec4 turbulenceNoise(vec3 p, int octaves, float lacunarity, float gain, uint seed) {
    vec4 sum = vec4(0.0);
    float amplitude = 1.0, frequency = 1.0;
    for (int i = 0; i < octaves; ++i) {
        vec4 n = gradientNoise(p * frequency, seed + uint(i));
        float sign = n.x < 0.0 ? -1.0 : 1.0;
        sum += amplitude * sign * vec4(n.x, frequency * n.yzw);
        amplitude *= gain;
        frequency *= lacunarity;
    }
    return sum;
}

float fbmAmplitude(int octaves, float gain) {
    float sum = 0.0, amplitude = 1.0;
    for (int i = 0; i < octaves; ++i) {
        sum += amplitude;
        amplitude *= gain;
    }
    return sum;
}

#endif
