// Fur strands as a density function over (u, v, height) (the lecture's volume texture, here a
// function rather than a 3D image: one hashed strand per cell costs no texture tap, and texture
// taps are what llvmpipe pays for). The uv square is cut into DENSITY x DENSITY cells; each cell
// holds one strand, a disc in (u, v) whose centre is hashed inside the cell and whose radius
// tapers from the root r0 = THICKNESS / 2 (in cell widths) to r0 (1 - TAPER) at its tip. Its
// length, a fraction of fur_length, is 1 - LENGTH_VARIATION * xi (xi hashed, uniform in [0, 1)),
// times the length map. The disc never leaves its cell (its centre stays r0 from the edges), so
// a point needs only its own cell's strand.
// The includer declares DENSITY (int), THICKNESS, TAPER, LENGTH_VARIATION (float).
#ifndef TEXEL_FUR_STRANDS_INC
#define TEXEL_FUR_STRANDS_INC

// An integer hash with good avalanche (the "lowbias32" constants published by C. Wellons).
uint furHash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float furUniform(uint h) { return float(h >> 8) * (1.0 / 16777216.0); } // [0, 1)

struct Strand {
    vec2 centre;  // in the cell, [0, 1)^2
    float size;   // its length, a fraction of fur_length
};

// The strand of `cell`; cells wrap at u, v = 1 (the sphere's and torus's seams), so a strand
// is the same on both sides of a seam.
Strand strandOf(ivec2 cell) {
    ivec2 c = ((cell % DENSITY) + DENSITY) % DENSITY;
    uint h0 = furHash(uint(c.x) + furHash(uint(c.y) ^ 0x9e3779b9u));
    uint h1 = furHash(h0 ^ 0x85ebca6bu), h2 = furHash(h1 ^ 0xc2b2ae35u);
    float r0 = 0.5 * THICKNESS;
    Strand s;
    s.centre = vec2(r0) + (1.0 - 2.0 * r0) * vec2(furUniform(h0), furUniform(h1));
    s.size = 1.0 - LENGTH_VARIATION * furUniform(h2);
    return s;
}

// The strand's radius (cell widths) at height h (fraction of fur_length), or a negative number
// above its tip.
float strandRadius(Strand s, float h, float lengthScale) {
    float len = s.size * lengthScale;
    if (h > len || len <= 0.0) return -1.0;
    return 0.5 * THICKNESS * (1.0 - TAPER * h / len);
}

// Coverage in [0, 1] of the pixel at cell coordinates c = uv * DENSITY at height h: 1 inside
// the strand, 0 outside, a linear ramp one pixel wide across its edge (`footprint`: the
// pixel's size in cell widths), so the covered area is right on average. `hard`: no ramp
// (the shadow caster's alpha test).
float strandCoverage(vec2 c, float h, float lengthScale, float footprint, bool hard) {
    ivec2 cell = ivec2(floor(c));
    Strand s = strandOf(cell);
    float r = strandRadius(s, h, lengthScale);
    if (r < 0.0) return 0.0;
    float d = length(c - vec2(cell) - s.centre);
    if (hard) return d <= r ? 1.0 : 0.0;
    return clamp(0.5 + (r - d) / max(footprint, 1e-6), 0.0, 1.0);
}

#endif
