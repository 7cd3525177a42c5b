// Built-in height fields ("几何纹理": a gray height map, darker = lower), as functions of the
// tiled coordinate s = uv_transform * uv with period 1 in both axes, valued in [0, 1] (0 the
// lowest, 1 the highest), each with its exact gradient dh/ds; and height images. CPU mirror for tests:
// tests/conformance/bump_reference.h (written from the formulas below, not from this file).
//   sine: h = (1 + sin(2 pi s) sin(2 pi t)) / 2, an egg crate of bumps and dips.
//   dome: h = (1 - r^2)^2 inside the circle of radius 1/2 around each tile's centre
//         (r = 2 |fract(s) - 1/2|), 0 outside: a smooth (C1) round bump per tile.
//   box:  h = b(fract(s)) b(fract(t)), b(x) = smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x):
//         a raised square on the middle half of each tile, its edges smoothstep ramps 0.1 tile
//         wide (a true step has a zero derivative almost everywhere: nothing to bump).
#ifndef TEXEL_HEIGHT_FIELDS_GLSL
#define TEXEL_HEIGHT_FIELDS_GLSL

#define TEXEL_HEIGHT_IMAGE 0
#define TEXEL_HEIGHT_SINE 1
#define TEXEL_HEIGHT_DOME 2
#define TEXEL_HEIGHT_BOX 3
// The material's solid texture as h (bump's procedural bump: solid_textures.glsl, solidHeight).
#define TEXEL_HEIGHT_SOLID 4

const float kHeightPi = 3.14159265358979;

vec2 sineHeightGradient(vec2 s) {
    vec2 a = 2.0 * kHeightPi * s;
    return kHeightPi * vec2(cos(a.x) * sin(a.y), sin(a.x) * cos(a.y));
}

vec2 domeHeightGradient(vec2 s) {
    vec2 d = fract(s) - 0.5;
    float r2 = 4.0 * dot(d, d);
    // d(r^2)/ds = 8 d; dh/ds = 2 (1 - r^2) * -(8 d).
    return r2 < 1.0 ? -16.0 * (1.0 - r2) * d : vec2(0.0);
}

// smoothstep(e0, e1, x) and its derivative 6 t (1 - t) / (e1 - e0).
vec2 smoothstepAndSlope(float e0, float e1, float x) {
    float t = clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return vec2(t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t) / (e1 - e0));
}

vec2 boxProfile(float x) { // (b, db/dx)
    return smoothstepAndSlope(0.2, 0.3, x) - smoothstepAndSlope(0.7, 0.8, x);
}

vec2 boxHeightGradient(vec2 s) {
    vec2 f = fract(s);
    vec2 bs = boxProfile(f.x), bt = boxProfile(f.y);
    return vec2(bs.y * bt.x, bs.x * bt.y);
}

// The values h(s) of the same fields (displacement moves the surface by them).
float sineHeight(vec2 s) {
    vec2 a = 2.0 * kHeightPi * s;
    return 0.5 * (1.0 + sin(a.x) * sin(a.y));
}

float domeHeight(vec2 s) {
    vec2 d = fract(s) - 0.5;
    float r2 = 4.0 * dot(d, d);
    return r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0;
}

float boxHeight(vec2 s) {
    vec2 f = fract(s);
    return boxProfile(f.x).x * boxProfile(f.y).x;
}

// By TEXEL_HEIGHT_* (a constant in every caller): h(s) and dh/ds.
float heightFieldValue(int kind, vec2 s) {
    if (kind == TEXEL_HEIGHT_SINE) return sineHeight(s);
    if (kind == TEXEL_HEIGHT_DOME) return domeHeight(s);
    if (kind == TEXEL_HEIGHT_BOX) return boxHeight(s);
    return 0.0;
}

vec2 heightFieldGradient(int kind, vec2 s) {
    if (kind == TEXEL_HEIGHT_SINE) return sineHeightGradient(s);
    if (kind == TEXEL_HEIGHT_DOME) return domeHeightGradient(s);
    if (kind == TEXEL_HEIGHT_BOX) return boxHeightGradient(s);
    return vec2(0.0);
}

// An upper bound of |dh/ds| (for culling displaced patches conservatively): sine pi
// (|(cos a sin b, sin a cos b)| <= 1); dome max 8 r (1 - r^2) = 16 / (3 sqrt 3) < 3.08; box
// each component at most max|b'| = 1.5 / 0.1 = 15, so |grad| <= 15 sqrt 2 < 21.22.
float heightFieldSlopeBound(int kind) {
    if (kind == TEXEL_HEIGHT_SINE) return kHeightPi;
    if (kind == TEXEL_HEIGHT_DOME) return 3.08;
    if (kind == TEXEL_HEIGHT_BOX) return 21.22;
    return 0.0;
}

// A height image: h is its (red) value, the image spanning one tile of s with repeat wrapping.
// dh/ds by central differences one texel of the mip level being sampled apart, at that level:
// `lod` is the level trilinear filtering reads (textureQueryLod(map, s).x, clamped to the
// chain), so a minified field is differentiated at the scale it is seen (no aliasing of its
// slope), and a magnified one a level-0 texel apart. A fractional lod steps 2^lod level-0 texels
// and blends the two levels, so the step changes continuously with distance.
vec2 imageHeightGradient(sampler2D map, vec2 s, float lod) {
    vec2 step = exp2(lod) / vec2(textureSize(map, 0));
    float east = textureLod(map, s + vec2(step.x, 0.0), lod).r;
    float west = textureLod(map, s - vec2(step.x, 0.0), lod).r;
    float north = textureLod(map, s + vec2(0.0, step.y), lod).r;
    float south = textureLod(map, s - vec2(0.0, step.y), lod).r;
    return vec2(east - west, north - south) / (2.0 * step);
}

#endif
