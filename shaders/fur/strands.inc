// Fur strands as a density function over (u, v, height) (the lecture's volume texture, here a
// function rather than a 3D image: one hashed strand per cell costs no texture tap, and texture
// taps are what llvmpipe pays for). The uv square is cut into DENSITY x DENSITY cells; each cell
// holds one strand, a disc in (u, v) whose centre is hashed inside the cell and whose radius
// tapers from the root r0 = THICKNESS / 2 (in cell widths) to r0 (1 - TAPER) at its tip. Its
// length, a fraction of fur_length, is 1 - LENGTH_VARIATION * xi (xi hashed, uniform in (0, 1)),
// times the length map at its root (LENGTH_MAP: 0 none, 1 the image furLengthMap (red: 0 bald,
// 1 full length), 2 the built-in bald patches). The disc never leaves its cell (its centre stays
// r0 from the edges), so a point needs only its own cell's strand.
// The one strand header of the fur's fragment shaders (shells, caster, fins): its constants are
// fur_technique.cpp's ids.
#ifndef TEXEL_FUR_STRANDS_INC
#define TEXEL_FUR_STRANDS_INC

layout(constant_id = 1) const int DENSITY = 64;
layout(constant_id = 2) const float THICKNESS = 0.7;
layout(constant_id = 3) const float TAPER = 0.8;
layout(constant_id = 4) const float LENGTH_VARIATION = 0.3;

// COORDINATES 0: the mesh's uv; 1: the base point's object position projected along the major
// axis of its object normal (a box projection, for meshes without uv; fur_density cells per
// object unit). Both are the base surface's, the same on every shell, so strands stand
// straight through the shells.
layout(constant_id = 9) const int COORDINATES = 0;
vec2 furCoordinates(vec2 uv, vec3 objectPosition, vec3 objectNormal) {
    if (COORDINATES == 0) return uv;
    vec3 a = abs(objectNormal);
    if (a.x >= a.y && a.x >= a.z) return objectPosition.yz;
    if (a.y >= a.z) return objectPosition.xz;
    return objectPosition.xy;
}

// An integer hash with good avalanche (the "lowbias32" constants published by C. Wellons).
uint furHash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// [0, 1) from a hash's top 24 bits.
float furUniform(uint h) {
    return float(h >> 8) * (1.0 / 16777216.0);
}

layout(constant_id = 8) const int LENGTH_MAP = 0;
layout(set = 0, binding = 6) uniform sampler2D furLengthMap; // R32F, repeating

// Built-in bald patches: value noise on a periodic 5 x 5 lattice over the fur coordinates
// (periodic, so the sphere's seam does not show), smoothstepped to 0 (bald) or 1.
float furPatches(vec2 p) {
    const int n = 5;
    vec2 q = p * float(n);
    ivec2 i = ivec2(floor(q));
    vec2 f = q - vec2(i);
    f = f * f * (3.0 - 2.0 * f);
    float v[4];
    for (int k = 0; k < 4; ++k) {
        ivec2 c = (((i + ivec2(k & 1, k >> 1)) % n) + n) % n;
        v[k] = furUniform(furHash(uint(c.x) * 7919u + uint(c.y) * 104729u + 17u));
    }
    float noise = mix(mix(v[0], v[1], f.x), mix(v[2], v[3], f.x), f.y);
    return smoothstep(0.3, 0.6, noise);
}

// The length map's factor for the strand rooted at `root` (fur coordinates / DENSITY).
float strandLengthScale(vec2 root) {
    if (LENGTH_MAP == 1) return textureLod(furLengthMap, root, 0.0).r;
    if (LENGTH_MAP == 2) return furPatches(root);
    return 1.0;
}

struct Strand {
    vec2 centre; // in the cell, [0, 1)^2
    float size;  // its length, a fraction of fur_length
};

// The strand of `cell`; cells wrap at u, v = 1 (the sphere's and torus's seams), so a strand
// is the same on both sides of a seam.
Strand strandOf(ivec2 cell) {
    // One hash per strand, its bits split: 11 and 11 for the centre, 10 for the length (one
    // hash costs a fraction of three on llvmpipe, and 1/2048 of a cell is finer than a pixel).
    ivec2 c = ((cell % DENSITY) + DENSITY) % DENSITY;
    uint h = furHash(uint(c.x + c.y * DENSITY) ^ 0x9e3779b9u);
    vec2 xi = vec2(float(h & 2047u), float((h >> 11) & 2047u)) * (1.0 / 2048.0);
    float r0 = 0.5 * THICKNESS;
    Strand s;
    s.centre = vec2(r0) + (1.0 - 2.0 * r0) * (xi + 0.5 / 2048.0);
    s.size = 1.0 - LENGTH_VARIATION * (float(h >> 22) + 0.5) * (1.0 / 1024.0);
    return s;
}

// The strand's radius (cell widths) at height h (fraction of fur_length), or a negative number
// above its tip.
float strandRadius(Strand s, float h, float lengthScale) {
    float len = s.size * lengthScale;
    if (h > len || len <= 0.0) return -1.0;
    return 0.5 * THICKNESS * (1.0 - TAPER * h / len);
}

// Coverage in [0, 1] of the pixel at cell coordinates c (fur coordinates * DENSITY) at height h:
// 1 inside the strand, 0 outside, a linear ramp one pixel wide across its edge (`footprint`: the
// pixel's size in cell widths), so the covered area is right on average. `hard`: no ramp
// (the shadow caster's alpha test).
float strandCoverage(vec2 c, float h, float footprint, bool hard) {
    ivec2 cell = ivec2(floor(c));
    Strand s = strandOf(cell);
    float r = strandRadius(s, h, strandLengthScale((vec2(cell) + s.centre) / float(DENSITY)));
    if (r < 0.0) return 0.0;
    float d = length(c - vec2(cell) - s.centre);
    if (hard) return d <= r ? 1.0 : 0.0;
    return clamp(0.5 + (r - d) / max(footprint, 1e-6), 0.0, 1.0);
}

#endif
