// Decal patterns: alpha over the decal's own coordinates (s, t) in [0, 1]^2, 0 outside. The
// colour is the decal's. One tile of the height fields of the same names
// (shaders/common/height_fields.glsl), so a bump-mapped surface shows the same shape.
// CPU mirror (for the detail polygons' outline): passes/decal/decal_geometry.cpp.
//   solid: 1
//   dome:  (1 - r^2)^2 inside r = 2 |(s, t) - 1/2| < 1
//   box:   b(s) b(t), b(x) = smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x)
#ifndef TEXEL_DECAL_PATTERNS_GLSL
#define TEXEL_DECAL_PATTERNS_GLSL

#define TEXEL_DECAL_SOLID 0
#define TEXEL_DECAL_DOME 1
#define TEXEL_DECAL_BOX 2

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

#endif
