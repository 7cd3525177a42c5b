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

// latticeHash(c) = fmix32(x ^ fmix32(y ^ fmix32(z ^ fmix32(seed)))): the CPU's bits. The corners
// of a cell share their (y, z) and z prefixes, so a cell takes 1 + 2 + 4 + 8 rounds, not 32.
uint latticeHash(ivec3 c, uint seed) {
    uint h = noiseFmix32(uint(c.z) ^ noiseFmix32(seed));
    h = noiseFmix32(uint(c.y) ^ h);
    return noiseFmix32(uint(c.x) ^ h);
}

// Perlin's grad(): the low four hash bits pick one of his 16 gradients (the 12 cube edges,
// (1,1,0), (-1,1,0), (0,-1,1), (0,-1,-1) twice) as u + v, u = x for h < 8 else y, v = y for
// h < 4, x for h = 12 or 14, else z, each negated by bits 0 and 1. Arithmetic, not a table
// indexed per lane: with a const table and 4 hash rounds per corner, a frame of 4-octave wood at
// 1280x720 took 2.1 s on lavapipe; with this and the shared hash prefixes, 0.16 s (BENCHMARKS.md).
vec3 noiseGradient(uint hash) {
    uint h = hash & 15u;
    float a = float(h < 8u), b = float(h < 4u), c = float(h == 12u || h == 14u);
    float su = 1.0 - 2.0 * float(h & 1u), sv = 1.0 - 2.0 * float((h >> 1) & 1u);
    return su * vec3(a, 1.0 - a, 0.0) + sv * vec3((1.0 - b) * c, b, (1.0 - b) * (1.0 - c));
}

// A corner's linear term dot(g, f - c) and its gradient g, from the corner's hash.
vec4 noiseCorner(uint hash, vec3 f, vec3 c) {
    vec3 g = noiseGradient(hash);
    return vec4(dot(g, f - c), g);
}

// Interpolates two (value, gradient) corners along `axis` by the fade s with derivative ds.
vec4 noiseLerp(vec4 a, vec4 b, float s, float ds, int axis) {
    vec4 r = mix(a, b, s);
    r[1 + axis] += (b.x - a.x) * ds;
    return r;
}

// Value noise's corner (engine/reference/noise.h): a random value in [-1, 1] from the corner's
// hash (its top 24 bits, exact in a float), constant over the cell, so its own gradient is 0.
vec4 noiseValueCorner(uint hash) {
    return vec4(float(hash >> 8u) * (2.0 / 16777215.0) - 1.0, 0.0, 0.0, 0.0);
}

// The corner term latticeNoise interpolates: gradient noise's dot(g, f - c) or value noise's
// random value, each with its gradient. `gradient` is a literal at every call: once Mesa
// inlines the call (it inlines every function) the choice is folded away, so each noise runs
// only its own corner code, with no branch at run time.
vec4 latticeCorner(bool gradient, uint hash, vec3 f, vec3 c) {
    if (gradient) return noiseCorner(hash, f, c);
    return noiseValueCorner(hash);
}

// The lattice walk of both noises at p, vec4(n, dn/dp): the corners' terms at the cell's eight
// corners, interpolated by the quintic fade s(t) = 6t^5 - 15t^4 + 10t^3 along x, then y, then z,
// carrying the derivative (noiseLerp). A 2D noise would be the same walk over four corners,
// with vec2 overloads of the corner functions.
vec4 latticeNoise(vec3 p, uint seed, bool gradient) {
    vec3 cellF = floor(p);
    ivec3 cell = ivec3(cellF);
    vec3 f = p - cellF;
    vec3 s = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    vec3 ds = 30.0 * f * f * (f * (f - 2.0) + 1.0);
    uint hs = noiseFmix32(seed);
    uint hz0 = noiseFmix32(uint(cell.z) ^ hs), hz1 = noiseFmix32(uint(cell.z + 1) ^ hs);
    uint h00 = noiseFmix32(uint(cell.y) ^ hz0), h10 = noiseFmix32(uint(cell.y + 1) ^ hz0);
    uint h01 = noiseFmix32(uint(cell.y) ^ hz1), h11 = noiseFmix32(uint(cell.y + 1) ^ hz1);
    uint x0 = uint(cell.x), x1 = uint(cell.x + 1);
    // Corner (i, j, k)'s hash is noiseFmix32(x_i ^ h_jk).
    vec4 x00 = noiseLerp(latticeCorner(gradient, noiseFmix32(x0 ^ h00), f, vec3(0, 0, 0)),
                         latticeCorner(gradient, noiseFmix32(x1 ^ h00), f, vec3(1, 0, 0)), s.x,
                         ds.x, 0);
    vec4 x10 = noiseLerp(latticeCorner(gradient, noiseFmix32(x0 ^ h10), f, vec3(0, 1, 0)),
                         latticeCorner(gradient, noiseFmix32(x1 ^ h10), f, vec3(1, 1, 0)), s.x,
                         ds.x, 0);
    vec4 x01 = noiseLerp(latticeCorner(gradient, noiseFmix32(x0 ^ h01), f, vec3(0, 0, 1)),
                         latticeCorner(gradient, noiseFmix32(x1 ^ h01), f, vec3(1, 0, 1)), s.x,
                         ds.x, 0);
    vec4 x11 = noiseLerp(latticeCorner(gradient, noiseFmix32(x0 ^ h11), f, vec3(0, 1, 1)),
                         latticeCorner(gradient, noiseFmix32(x1 ^ h11), f, vec3(1, 1, 1)), s.x,
                         ds.x, 0);
    vec4 y0 = noiseLerp(x00, x10, s.y, ds.y, 1);
    vec4 y1 = noiseLerp(x01, x11, s.y, ds.y, 1);
    return noiseLerp(y0, y1, s.z, ds.z, 2);
}

// Improved noise at p: vec4(n, dn/dp).
vec4 gradientNoise(vec3 p, uint seed) {
    return latticeNoise(p, seed, true);
}

// Value noise (engine/reference/noise.h): the corners' random values interpolated by the same
// quintic fade, with its analytic gradient: vec4(v, dv/dp).
vec4 valueNoise(vec3 p, uint seed) {
    return latticeNoise(p, seed, false);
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
