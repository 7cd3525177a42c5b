// A true 2D gradient noise (CPU reference: engine/reference/noise2d.h, which states the
// formula): Perlin's improved noise (2002) reduced to the plane, four corners a cell instead of
// the eight that the z = 0 slice of the 3D noise (noise.glsl) evaluates, with a gradient set of
// its own, 8 unit directions 45 degrees apart (noiseGradient2d; the slice's are the 3D set's
// projections: unequal lengths, 6 along y against 4 along x, so it is not isotropic). It is
// noise.glsl's lattice walk stopped after one face: the corner hash is latticeHash of (x, y, 0),
// with the same shared prefix. Returns vec3(value, d value / dp), value in [-1, 1].
#ifndef TEXEL_NOISE2D_GLSL
#define TEXEL_NOISE2D_GLSL
#include "noise.glsl"

// sqrt 2 times the corner sum: its largest value, at a cell's centre with the four gradients
// pointing away from their corners, is 1.
vec3 gradientNoise2d(vec2 p, uint seed) {
    uint hz = noiseFmix32(0u ^ noiseFmix32(seed)); // z = 0
    vec4 n = latticeFace(LATTICE_GRADIENT_2D, latticeCell(vec3(p, 0.0)), hz, 0.0);
    return 1.41421356237309505 * n.xyz;
}

#endif
