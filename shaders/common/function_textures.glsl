// Function textures ("函数纹理"), evaluated per fragment and box-filtered analytically over the
// pixel footprint: the box is the axis-aligned rectangle bounding the footprint parallelogram
// spanned by the uv derivatives, w = |duv/dx| + |duv/dy| per axis. Each pattern is a product
// of 1-D patterns, so its box average is the product of 1-D averages, each the difference of
// an antiderivative (exact, no supersampling). CPU mirror: engine/reference/mapping_textures.h.
// Colours are sRGB bytes (as in the baked images of builtin_textures.cpp), blended in linear.
#ifndef TEXEL_FUNCTION_TEXTURES_GLSL
#define TEXEL_FUNCTION_TEXTURES_GLSL

#define TEXEL_FN_IMAGE 0
#define TEXEL_FN_CHECKER 1
#define TEXEL_FN_STRIPES 2
#define TEXEL_FN_GRID 3
#define TEXEL_FN_UV_GRID 4
#define TEXEL_FN_WHITE 5

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}
vec3 srgbBytes(float r, float g, float b) { return srgbToLinear(vec3(r, g, b) / 255.0); }

// Antiderivative of the square wave s = +1 on [2k, 2k+1), -1 on [2k+1, 2k+2): a triangle wave.
vec2 squareWaveIntegral(vec2 x) { return 1.0 - abs(2.0 * fract(0.5 * x) - 1.0); }
// Mean of s over [x - w/2, x + w/2]; the point value where w is below 1e-4 cells (a difference
// of antiderivatives that close is float rounding, not an average).
vec2 squareWaveMean(vec2 x, vec2 w) {
    vec2 point = 1.0 - 2.0 * step(0.5, fract(0.5 * x));
    vec2 box = (squareWaveIntegral(x + 0.5 * w) - squareWaveIntegral(x - 0.5 * w)) / w;
    return mix(box, point, lessThan(w, vec2(1e-4)));
}
// Antiderivative of the line indicator [fract(x) < width].
vec2 lineIntegral(vec2 x, float width) { return floor(x) * width + min(fract(x), vec2(width)); }
vec2 lineMean(vec2 x, vec2 w, float width) {
    vec2 point = vec2(lessThan(fract(x), vec2(width)));
    vec2 box = (lineIntegral(x + 0.5 * w, width) - lineIntegral(x - 0.5 * w, width)) / w;
    return mix(box, point, lessThan(w, vec2(1e-4)));
}

// Footprint of p = uv * cells in cell units, never zero (a point sample is the limit w -> 0).
vec2 footprint(vec2 dx, vec2 dy, float cells) { return max((abs(dx) + abs(dy)) * cells, vec2(1e-6)); }

// The lecture's checkerboard carpet: 8 x 8 cells per unit of uv, cell (0, 0) light.
vec3 checkerTexture(vec2 uv, vec2 dx, vec2 dy) {
    vec2 s = squareWaveMean(uv * 8.0, footprint(dx, dy, 8.0));
    float light = 0.5 + 0.5 * s.x * s.y;
    return mix(srgbBytes(40.0, 40.0, 40.0), srgbBytes(230.0, 230.0, 230.0), light);
}

// 16 stripes along u.
vec3 stripesTexture(vec2 uv, vec2 dx, vec2 dy) {
    float s = squareWaveMean(uv * 16.0, footprint(dx, dy, 16.0)).x;
    return mix(srgbBytes(200.0, 60.0, 40.0), srgbBytes(240.0, 210.0, 120.0), 0.5 + 0.5 * s);
}

// Coverage of grid lines (width `width` of a cell at the start of each of `cells` cells).
float gridCoverage(vec2 uv, vec2 dx, vec2 dy, float cells, float width) {
    vec2 a = lineMean(uv * cells, footprint(dx, dy, cells), width);
    return 1.0 - (1.0 - a.x) * (1.0 - a.y);
}

// Dark lines every 1/8 (1/32 of a cell wide) on a light ground.
vec3 gridTexture(vec2 uv, vec2 dx, vec2 dy) {
    return mix(srgbBytes(220.0, 220.0, 220.0), srgbBytes(30.0, 30.0, 30.0),
               gridCoverage(uv, dx, dy, 8.0, 1.0 / 32.0));
}

// Orientation and seams made visible: red grows with u, green with v, blue is high on the
// u < 1/2 half; white lines every 1/8 (3/64 of a cell wide) and a black diagonal from the
// top-left corner in the first cell (a mirrored mapping turns it into the other diagonal).
vec3 uvGridTexture(vec2 uv, vec2 dx, vec2 dy) {
    vec2 f = fract(uv);
    vec3 base = srgbBytes(40.0 + 200.0 * f.x, 40.0 + 200.0 * f.y, f.x < 0.5 ? 200.0 : 60.0);
    if (f.x < 0.125 && f.y < 0.125 && abs(f.x - f.y) < 4.0 / 512.0) base = vec3(0.0);
    return mix(base, vec3(1.0), gridCoverage(uv, dx, dy, 8.0, 3.0 / 64.0));
}

// dx = dy = 0 is a point sample (unfiltered: what nearest and bilinear mean for a function).
vec3 functionTexture(int fn, vec2 uv, vec2 dx, vec2 dy) {
    if (fn == TEXEL_FN_CHECKER) return checkerTexture(uv, dx, dy);
    if (fn == TEXEL_FN_STRIPES) return stripesTexture(uv, dx, dy);
    if (fn == TEXEL_FN_GRID) return gridTexture(uv, dx, dy);
    if (fn == TEXEL_FN_UV_GRID) return uvGridTexture(uv, dx, dy);
    return vec3(1.0);
}

// The anisotropic filter's analogue for function textures: the footprint parallelogram cut into
// k = ceil(|major| / |minor|) (at most 16) pieces along its longer side, each box-filtered over
// its own bounding box, averaged -- as an anisotropic sampler takes k probes along the major
// axis, so the blur across the minor axis stays one pixel wide.
vec3 functionTextureAnisotropic(int fn, vec2 uv, vec2 dx, vec2 dy) {
    bool xMajor = dot(dx, dx) >= dot(dy, dy);
    vec2 major = xMajor ? dx : dy, minor = xMajor ? dy : dx;
    int k = clamp(int(ceil(length(major) / max(length(minor), 1e-12))), 1, 16);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < k; ++i)
        sum += functionTexture(fn, uv + ((float(i) + 0.5) / float(k) - 0.5) * major, major / float(k), minor);
    return sum / float(k);
}

#endif
