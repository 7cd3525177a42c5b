// Decal patterns: alpha over the decal's own coordinates (s, t) in [0, 1]^2, 0 outside, and an
// RGB tint (white for the built-in functions). One tile of the height fields of the same names
// (shaders/common/height_fields.glsl), so a bump-mapped surface shows the same shape.
// CPU mirror (for the detail polygons' outline): passes/decal/decal_geometry.cpp.
//   solid: 1
//   dome:  (1 - r^2)^2 inside r = 2 |(s, t) - 1/2| < 1
//   box:   b(s) b(t), b(x) = smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x)
//   image: the pattern image (engine/io/load_pattern.h): R8G8B8A8_SRGB, so sampling gives
//          linear RGB and the alpha as stored. Compiled in only with IMAGE=1 (the variant
//          that has the binding PATTERN_BINDING, defined by the includer).
#ifndef TEXEL_DECAL_PATTERNS_GLSL
#define TEXEL_DECAL_PATTERNS_GLSL

#define TEXEL_DECAL_SOLID 0
#define TEXEL_DECAL_DOME 1
#define TEXEL_DECAL_BOX 2

#if IMAGE
layout(set = 0, binding = PATTERN_BINDING) uniform sampler2D patternMap;
#endif

float decalProfile(float x) { return smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x); }

float decalAlpha(int pattern, vec2 st) {
    if (any(lessThan(st, vec2(0.0))) || any(greaterThan(st, vec2(1.0)))) return 0.0;
    if (pattern == TEXEL_DECAL_DOME) {
        vec2 d = st - 0.5;
        float r2 = 4.0 * dot(d, d);
        return r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0;
    }
    if (pattern == TEXEL_DECAL_BOX) return decalProfile(st.x) * decalProfile(st.y);
    return 1.0;
}

// The pattern at st (tint, alpha): the image sampled with the given derivatives, or a built-in
// function (tint white). 0 outside the square.
vec4 decalPattern(int pattern, vec2 st, vec2 dx, vec2 dy) {
#if IMAGE
    if (any(lessThan(st, vec2(0.0))) || any(greaterThan(st, vec2(1.0)))) return vec4(1.0, 1.0, 1.0, 0.0);
    return textureGrad(patternMap, st, dx, dy);
#else
    return vec4(1.0, 1.0, 1.0, decalAlpha(pattern, st));
#endif
}

#endif
