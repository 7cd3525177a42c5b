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

// noise2d.glsl's gradient set: direction (hash & 7) * 45 degrees, unit length, by arithmetic
// (no table: see noiseGradient).
vec2 noiseGradient2d(uint hash) {
    uint h = hash & 7u, k = h >> 1;
    const float r = 0.70710678118654752; // 1 / sqrt 2
    // Even h: the axes (1, 0), (0, 1), (-1, 0), (0, -1); odd h: the diagonals between them.
    vec2 axis = vec2(float(k == 0u) - float(k == 2u), float(k == 1u) - float(k == 3u));
    vec2 diagonal = r * vec2(k == 0u || k == 3u ? 1.0 : -1.0, k < 2u ? 1.0 : -1.0);
    return mix(diagonal, axis, float((h & 1u) == 0u));
}

// A plane corner's linear term dot(g, f - c) and its gradient g (z: 0).
vec4 noiseCorner2d(uint hash, vec2 f, vec2 c) {
    vec2 g = noiseGradient2d(hash);
    return vec4(dot(g, f - c), g, 0.0);
}

// Value noise's corner (engine/reference/noise.h): a random value in [-1, 1] from the corner's
// hash (its top 24 bits, exact in a float), constant over the cell, so its own gradient is 0.
vec4 noiseValueCorner(uint hash) {
    return vec4(float(hash >> 8u) * (2.0 / 16777215.0) - 1.0, 0.0, 0.0, 0.0);
}

// The corner terms the lattice walk interpolates. `corner` is a literal at every call: once
// Mesa inlines the call (it inlines every function) the choice is folded away, so each noise
// runs only its own corner code, with no branch at run time.
const int LATTICE_GRADIENT = 0;    // gradient noise: dot(g, f - c), g from Perlin's 16
const int LATTICE_GRADIENT_2D = 1; // 2D gradient noise: the same in the plane, g from 8
const int LATTICE_VALUE = 2;       // value noise: a random value, gradient 0

vec4 latticeCorner(int corner, uint hash, vec3 f, vec3 c) {
    if (corner == LATTICE_GRADIENT) return noiseCorner(hash, f, c);
    if (corner == LATTICE_GRADIENT_2D) return noiseCorner2d(hash, f.xy, c.xy);
    return noiseValueCorner(hash);
}

// The cell holding p: its lowest corner, f = p - corner and the quintic fade
// s(t) = 6t^5 - 15t^4 + 10t^3 of f with its derivative ds.
struct LatticeCell {
    ivec3 corner;
    vec3 f, s, ds;
};

LatticeCell latticeCell(vec3 p) {
    vec3 cornerF = floor(p);
    vec3 f = p - cornerF;
    return LatticeCell(ivec3(cornerF), f, f * f * f * (f * (f * 6.0 - 15.0) + 10.0),
                       30.0 * f * f * (f * (f - 2.0) + 1.0));
}

// The lattice walk, in three steps, carrying the derivative (noiseLerp). Corner (i, j, k)'s hash
// is noiseFmix32(x_i ^ h_jk), h_jk = noiseFmix32(y_j ^ h_k), h_k = noiseFmix32(z_k ^
// noiseFmix32(seed)) (latticeHash with the cell's shared prefixes: 1 + 2 + 4 + 8 rounds).
// The x edge at (y_j, z_k) = c.yz, h_jk given: its two corners interpolated along x.
vec4 latticeEdge(int corner, LatticeCell cell, uint hjk, vec2 c) {
    uint x0 = uint(cell.corner.x), x1 = uint(cell.corner.x + 1);
    return noiseLerp(latticeCorner(corner, noiseFmix32(x0 ^ hjk), cell.f, vec3(0.0, c)),
                     latticeCorner(corner, noiseFmix32(x1 ^ hjk), cell.f, vec3(1.0, c)),
                     cell.s.x, cell.ds.x, 0);
}

// The face at z_k (c = 0 or 1), h_k given: its two x edges interpolated along y. A 2D noise's
// whole walk (noise2d.glsl, at z = 0).
vec4 latticeFace(int corner, LatticeCell cell, uint hk, float c) {
    uint h0k = noiseFmix32(uint(cell.corner.y) ^ hk);
    uint h1k = noiseFmix32(uint(cell.corner.y + 1) ^ hk);
    return noiseLerp(latticeEdge(corner, cell, h0k, vec2(0.0, c)),
                     latticeEdge(corner, cell, h1k, vec2(1.0, c)), cell.s.y, cell.ds.y, 1);
}

// The 3D walk at p, vec4(n, dn/dp): the cell's two faces interpolated along z.
vec4 latticeNoise(vec3 p, uint seed, int corner) {
    LatticeCell cell = latticeCell(p);
    uint hs = noiseFmix32(seed);
    uint h0 = noiseFmix32(uint(cell.corner.z) ^ hs);
    uint h1 = noiseFmix32(uint(cell.corner.z + 1) ^ hs);
    return noiseLerp(latticeFace(corner, cell, h0, 0.0), latticeFace(corner, cell, h1, 1.0),
                     cell.s.z, cell.ds.z, 2);
}

// Improved noise at p: vec4(n, dn/dp).
vec4 gradientNoise(vec3 p, uint seed) {
    return latticeNoise(p, seed, LATTICE_GRADIENT);
}

// Value noise (engine/reference/noise.h): the corners' random values interpolated by the same
// quintic fade, with its analytic gradient: vec4(v, dv/dp).
vec4 valueNoise(vec3 p, uint seed) {
    return latticeNoise(p, seed, LATTICE_VALUE);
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
