// Texture filters of the forward pass beyond the samplers (docs/filtering.md):
//   sat        box average over the axis-aligned rectangle bounding the pixel's footprint, from
//              a summed-area table (Crow 1984): 4 corner values per rectangle, each bilinearly
//              interpolated, repeat wrapping by whole periods (no clamping).
//   reference  the lecture's exact method ("将像素所对应的纹理坐标空间中的四边形内的所有纹素的值
//              作加权平均"): the pixel's four corners mapped onto the surface and into texture
//              space, the texture integrated over that quadrilateral, area-weighted.
// CPU mirror of both: engine/reference/exact_footprint.h.
#ifndef TEXEL_FILTERS_GLSL
#define TEXEL_FILTERS_GLSL
#include "frame.glsl"

#define TEXEL_FILTER_NEAREST 0
#define TEXEL_FILTER_BILINEAR 1
#define TEXEL_FILTER_TRILINEAR 2
#define TEXEL_FILTER_ANISOTROPIC 3
#define TEXEL_FILTER_SAT 4
#define TEXEL_FILTER_REFERENCE 5

// passes/sat's float layout: per texel the sum of (texel - mean) over x' <= x, y' <= y.
layout(set = 0, binding = 3, std430) readonly buffer SatTable { vec4 satValues[]; };
layout(set = 0, binding = 4, std430) readonly buffer SatMean { vec4 satMean; };

// ---- sat --------------------------------------------------------------------------------------

// I(X, Y): the integral of (texel - mean) over [0, X] x [0, Y] in texel units, at an integer
// corner 0 <= X <= W, 0 <= Y <= H; the table's inclusive sum S(X - 1, Y - 1).
vec4 satCorner(ivec2 c, ivec2 size) {
    if (c.x <= 0 || c.y <= 0) return vec4(0.0);
    return satValues[(c.y - 1) * size.x + (c.x - 1)];
}

// I at a real point of [0, W] x [0, H]. The texture as texels (piecewise constant) has an
// integral that is bilinear inside each cell of the corner grid, so bilinear interpolation of
// the four corners is exact, and the filter is continuous in the rectangle's edges.
vec4 satIntegral(vec2 p, ivec2 size) {
    vec2 cell = clamp(floor(p), vec2(0.0), vec2(size - 1));
    vec2 t = p - cell;
    ivec2 i = ivec2(cell);
    vec4 a = satCorner(i, size), b = satCorner(i + ivec2(1, 0), size);
    vec4 c = satCorner(i + ivec2(0, 1), size), d = satCorner(i + ivec2(1, 1), size);
    return mix(mix(a, b, t.x), mix(c, d, t.x), t.y);
}

// Mean of the repeat-wrapped texture over [lo, hi] (texel units, lo < hi, any size). With
// x = q W + r (0 <= r < W) the integral of the periodic texture over [0, x] x [0, y] is
//   F = qx qy I(W, H) + qx I(W, ry) + qy I(rx, H) + I(rx, ry),
// so a rectangle crossing the texture's edge is split into its pieces in every period
// (a footprint wider than the texture counts each whole period once, not clamped).
// The box sum F(x1,y1) - F(x0,y1) - F(x1,y0) + F(x0,y0) needs 9 values of I.
vec3 satBoxMean(vec2 lo, vec2 hi, ivec2 size) {
    vec2 s = vec2(size);
    // Shift by whole periods so the numbers stay small (float32).
    vec2 shift = floor(0.5 * (lo + hi) / s) * s;
    lo -= shift;
    hi -= shift;
    vec2 q0 = floor(lo / s), q1 = floor(hi / s);
    vec2 r0 = clamp(lo - q0 * s, vec2(0.0), s), r1 = clamp(hi - q1 * s, vec2(0.0), s);
    vec4 total = satCorner(size, size);
    vec4 inner = satIntegral(r1, size) - satIntegral(vec2(r0.x, r1.y), size) -
                 satIntegral(vec2(r1.x, r0.y), size) + satIntegral(r0, size);
    vec4 columns = satIntegral(vec2(s.x, r1.y), size) - satIntegral(vec2(s.x, r0.y), size); // x period
    vec4 rows = satIntegral(vec2(r1.x, s.y), size) - satIntegral(vec2(r0.x, s.y), size);    // y period
    vec2 dq = q1 - q0;
    vec4 sum = dq.x * dq.y * total + dq.x * columns + dq.y * rows + inner;
    vec2 extent = hi - lo;
    return (sum / (extent.x * extent.y) + satMean).rgb;
}

// The sat filter at a texture coordinate with screen-space derivatives: the footprint
// parallelogram's bounding box, w = |duv/dx| + |duv/dy| per axis (the function textures' box),
// at least one texel wide (a one-texel box over the texels is the bilinear tent, so
// magnification looks like bilinear filtering instead of blocks).
vec3 satFilter(vec2 uv, vec2 dx, vec2 dy, ivec2 size) {
    vec2 s = vec2(size);
    vec2 c = uv * s;
    vec2 w = max((abs(dx) + abs(dy)) * s, vec2(1.0));
    return satBoxMean(c - 0.5 * w, c + 0.5 * w, size);
}

// ---- reference ------------------------------------------------------------------------------

// Texture coordinates of the pixel's four corners, in the order (-,-), (+,-), (+,+), (-,+) of
// (x, y) half-pixel offsets: each corner's ray from the camera meets the surface's tangent plane
// at this fragment (the surface itself for a plane), and the coordinate there is the affine
// extension of the mapping over that plane (exact for uv and planar mappings on planar
// geometry; a first-order approximation on curved surfaces or curved mappings).
//   ray direction e = (P - eye) / w_clip is affine in the pixel position (a pinhole camera), so
//   dFdx(e), dFdy(e) are exactly the per-pixel steps; uv(Q) = uv + k.x duv/dx + k.y duv/dy with
//   Q - P = k.x dP/dx + k.y dP/dy + k.z n.
// Rays that miss the plane (above the horizon) are cut at the far plane.
void pixelCornerUVs(vec3 P, vec2 uv, vec2 duvdx, vec2 duvdy, out vec2 corners[4]) {
    vec3 eye = frame.cameraPosition.xyz;
    float wClip = (frame.viewProj * vec4(P, 1.0)).w;
    vec3 e = (P - eye) / wClip;
    vec3 ex = dFdx(e), ey = dFdy(e);
    vec3 px = dFdx(P), py = dFdy(P);
    vec3 n = cross(px, py);
    mat3 toBasis = inverse(mat3(px, py, n));
    float planeDistance = dot(P - eye, n);
    const vec2 offsets[4] = vec2[4](vec2(-0.5, -0.5), vec2(0.5, -0.5), vec2(0.5, 0.5), vec2(-0.5, 0.5));
    for (int i = 0; i < 4; ++i) {
        vec3 dir = e + offsets[i].x * ex + offsets[i].y * ey;
        float denom = dot(dir, n);
        float t = denom * planeDistance > 0.0 ? planeDistance / denom : frame.cameraPosition.w;
        t = min(t, frame.cameraPosition.w);
        vec3 k = toBasis * (eye + t * dir - P);
        corners[i] = uv + k.x * duvdx + k.y * duvdy;
    }
}

// Samples per axis of the quadrilateral: two per texel (cell) of its side, at least 16 and at
// most 48, i.e. 256 to 2304 samples a pixel. The texture is a step function, so a pixel on an
// edge between texels gets its coverage quantized to about 1/(2n) per axis: n >= 16 keeps that
// under ~3% of the step. `density` converts uv to texels (or function-texture cells).
int referenceSamplesPerAxis(vec2 corners[4], vec2 density) {
    vec2 a = (corners[2] - corners[0]) * density, b = (corners[3] - corners[1]) * density;
    float area = 0.5 * abs(a.x * b.y - a.y * b.x);
    return clamp(int(ceil(2.0 * sqrt(area))), 16, 48);
}

#endif
