// A true 2D gradient noise (CPU reference: engine/reference/noise2d.h, which states the
// formula): Perlin's improved noise (2002) reduced to the plane, four corners a cell instead of
// the eight that the z = 0 slice of the 3D noise (noise.glsl) evaluates, with a gradient set of
// its own, 8 unit directions 45 degrees apart (the slice's are the 3D set's projections:
// unequal lengths, 6 along y against 4 along x, so it is not isotropic). The corner hash is
// noise.glsl's latticeHash of (x, y, 0), with the same shared prefix. Returns
// vec3(value, d value / dp), value in [-1, 1].
#ifndef TEXEL_NOISE2D_GLSL
#define TEXEL_NOISE2D_GLSL
#include "noise.glsl"

// Direction (hash & 7) * 45 degrees, unit length, by arithmetic (no table: see noiseGradient).
vec2 noiseGradient2d(uint hash) {
    uint h = hash & 7u, k = h >> 1;
    const float r = 0.70710678118654752; // 1 / sqrt 2
    // Even h: the axes (1, 0), (0, 1), (-1, 0), (0, -1); odd h: the diagonals between them.
    vec2 axis = vec2(float(k == 0u) - float(k == 2u), float(k == 1u) - float(k == 3u));
    vec2 diagonal = r * vec2(k == 0u || k == 3u ? 1.0 : -1.0, k < 2u ? 1.0 : -1.0);
    return mix(diagonal, axis, float((h & 1u) == 0u));
}

// A corner's linear term dot(g, f - c) and its gradient g.
vec3 noiseCorner2d(uint hash, vec2 f, vec2 c) {
    vec2 g = noiseGradient2d(hash);
    return vec3(dot(g, f - c), g);
}

vec3 noiseLerp2d(vec3 a, vec3 b, float s, float ds, int axis) {
    vec3 r = mix(a, b, s);
    r[1 + axis] += (b.x - a.x) * ds;
    return r;
}

// sqrt 2 times the corner sum: its largest value, at a cell's centre with the four gradients
// pointing away from their corners, is 1.
vec3 gradientNoise2d(vec2 p, uint seed) {
    vec2 cellF = floor(p);
    ivec2 cell = ivec2(cellF);
    vec2 f = p - cellF;
    vec2 s = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    vec2 ds = 30.0 * f * f * (f * (f - 2.0) + 1.0);
    uint hz = noiseFmix32(0u ^ noiseFmix32(seed)); // z = 0
    uint h0 = noiseFmix32(uint(cell.y) ^ hz), h1 = noiseFmix32(uint(cell.y + 1) ^ hz);
    uint x0 = uint(cell.x), x1 = uint(cell.x + 1);
    vec3 y0 = noiseLerp2d(noiseCorner2d(noiseFmix32(x0 ^ h0), f, vec2(0, 0)),
                          noiseCorner2d(noiseFmix32(x1 ^ h0), f, vec2(1, 0)), s.x, ds.x, 0);
    vec3 y1 = noiseLerp2d(noiseCorner2d(noiseFmix32(x0 ^ h1), f, vec2(0, 1)),
                          noiseCorner2d(noiseFmix32(x1 ^ h1), f, vec2(1, 1)), s.x, ds.x, 0);
    return 1.41421356237309505 * noiseLerp2d(y0, y1, s.y, ds.y, 1);
}

#endif
