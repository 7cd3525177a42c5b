#version 460
#extension GL_GOOGLE_include_directive : require
// Displacement by tessellation, control stage: one quad patch per cell of a GRID_U x GRID_V
// grid over the shape's (u, v) square (its index from patch.vert.glsl). Each edge's level is
// its projected length in pixels over the target (levelScale(): the focal length in pixels /
// tess_edge_pixels): the edge's chord between its two displaced end points, over the camera's
// distance to its midpoint (the edge seen as a sphere of its length, so an edge seen end-on
// still counts). A shared edge is computed from the same two points by both patches, so both
// give it the same level and the surface stays crack-free. Clamped to [1, MAX_LEVEL]
// (tess_max_level and the device limit); ERROR_LEVELS replaces the length by the flat
// triangles' screen-space error (below); UNIFORM_LEVEL > 0 puts one level everywhere (the
// benchmark's baseline).
// Culling (levels 0 drop the patch; CULL): a patch whose bounding sphere, padded by the largest
// displacement, is outside a frustum plane; and, on closed shapes (CULL_BACK), a patch that is
// back-facing at every point even after displacement (the test below).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "displaced_surface.glsl"

layout(vertices = 1) out;

layout(location = 0) in int patchIndexIn[]; // the patch's index in the grid (patch.vert.glsl)
layout(location = 0) patch out int patchIndex;

layout(constant_id = 0) const int SURFACE = TEXEL_SURFACE_PLANE;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;
layout(constant_id = 4) const int GRID_U = 16;
layout(constant_id = 5) const int GRID_V = 16;
layout(constant_id = 6) const float MAX_LEVEL = 64.0;
layout(constant_id = 7) const float UNIFORM_LEVEL = 0.0;
layout(constant_id = 8) const bool CULL = true;
layout(constant_id = 9) const bool CULL_BACK = false;
layout(constant_id = 10) const bool SHADOW = false;
layout(constant_id = 11) const bool ERROR_LEVELS = false;
layout(constant_id = 13) const bool RANGE_LEVELS = false;

// RANGE_LEVELS (ERROR_LEVELS on a height image): the min-max chain of the height image
// (passes/displacement/height_range.h), level L texel = (-min, max) of h over its node.
layout(set = 0, binding = 8) uniform sampler2D heightRange;

vec3 toWorld(vec3 p) { return (draw.model * vec4(p, 1.0)).xyz; }

// The camera's focal length in pixels over the target: draw.technique.z = image height / (2
// tess_edge_pixels) times 1 / tan(fov / 2) = |row 1 of viewProj| (the view's rows are unit).
float levelScale() {
    mat4 m = frame.viewProj;
    return draw.technique.z * length(vec3(m[0][1], m[1][1], m[2][1]));
}

float edgeLevel(vec3 a, vec3 b, float scale) {
    float d = max(distance(frame.cameraPosition.xyz, 0.5 * (a + b)), 1e-6);
    return clamp(distance(a, b) * scale / d, 1.0, MAX_LEVEL);
}

// Screen-space error levels (ERROR_LEVELS, tess_error_pixels): from how far the flat triangles
// stray from the displaced surface, not from how long their edges are. A smooth curve's chord
// over a span s deviates from it by about s^2 |curvature| / 8, so an edge whose chord deviates
// e pixels, cut into n segments, leaves e / n^2: n = sqrt(e / target). e is measured at the
// edge's quarter points (the same floats from both patches sharing the edge: still crack-free)
// and projected as edgeLevel() projects a length (over the camera's distance to its midpoint;
// the deviation's full 3D length, so a deviation along the view ray counts too). A flat edge
// gets level 1 whatever its size. The model holds while a patch is smaller than the height
// field's bumps (the default 16 x 16 patches over 6 dome tiles); a bump narrower than a
// quarter of a patch can be missed.
const float kQuarter[3] = float[3](0.25, 0.5, 0.75);

vec3 surfaceAt(vec2 uv, float spacing) {
    return toWorld(displacedPoint(SURFACE, HEIGHT, uv, spacing));
}

float errorLevel(float worldError, vec3 at, float scale) {
    float d = max(distance(frame.cameraPosition.xyz, at), 1e-6);
    return clamp(sqrt(worldError * scale / d), 1.0, MAX_LEVEL);
}

float edgeErrorLevel(vec2 a, vec2 b, vec3 pa, vec3 pb, float scale, float spacing) {
    float e = 0.0;
    for (int i = 0; i < 3; ++i)
        e = max(e,
                distance(surfaceAt(mix(a, b, kQuarter[i]), spacing), mix(pa, pb, kQuarter[i])));
    return errorLevel(e, 0.5 * (pa + pb), scale);
}

// The inside: the 3 x 3 quarter points against the bilinear patch through the corners.
float innerErrorLevel(vec2 c00, vec2 c11, vec3 p00, vec3 p10, vec3 p01, vec3 p11, float scale,
                      float spacing) {
    float e = 0.0;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            vec2 t = vec2(kQuarter[i], kQuarter[j]);
            vec3 bilinear = mix(mix(p00, p10, t.x), mix(p01, p11, t.x), t.y);
            e = max(e, distance(surfaceAt(mix(c00, c11, t), spacing), bilinear));
        }
    return errorLevel(e, 0.25 * (p00 + p10 + p01 + p11), scale);
}

// Range levels (RANGE_LEVELS): a detailed height map has bumps narrower than the quarter points
// above, so the sampled error misses them (on a 1024^2 stone map the levels stay coarse at any
// tess_error_pixels). Instead the relief is bounded by the height's own max and min over the
// edge or patch: the flat triangles between displaced vertices whose h all lie in [min, max]
// stray from the displaced surface by at most height_scale (max - min) along N (world scale
// applied). That bound e0 is read from the min-max chain in at most 9 fetches (the level whose
// texels cover the span, wrapped like the image). How it falls with subdivision is measured
// too: e1, the largest bound over the halves (quadrants inside), gives e(n) ~ e0 n^-a with
// a = log2(e0 / e1), clamped to [0.5, 1] (1 for a smooth slope, 0.5 for rough noise); the level
// is the n at which e(n) projects to tess_error_pixels. Both patches sharing an edge read the
// same texels from the same floats, so edges stay crack-free.
float heightRangeOver(vec2 lo, vec2 hi) {
    ivec2 size = textureSize(heightRange, 0);
    int levels = textureQueryLevels(heightRange);
    // Level-0 cell i lies between texel centres i and i + 1: s in [(i + 1/2), (i + 3/2)] / size.
    const float pad = 1e-4; // float rounding of the box: reach one cell further
    ivec2 c0 = ivec2(floor((lo - pad) * vec2(size) - 0.5));
    ivec2 c1 = ivec2(floor((hi + pad) * vec2(size) - 0.5));
    ivec2 span = c1 - c0 + 1;
    int level = clamp(int(ceil(log2(float(max(span.x, span.y))))), 0, levels - 1);
    ivec2 x0, x1, sl;
    for (;; ++level) {
        sl = textureSize(heightRange, level);
        // A level of an odd size (mipgen's 3-tap box) reaches one texel further each side.
        ivec2 margin = ivec2(notEqual(sl << level, size));
        x0 = ivec2(floor(vec2(c0) * vec2(sl) / vec2(size))) - margin;
        x1 = ivec2(floor(vec2(c1) * vec2(sl) / vec2(size))) + margin;
        if (level >= levels - 1 || all(lessThanEqual(x1 - x0, ivec2(2)))) break;
    }
    x1 = min(x1, x0 + sl - 1); // a box wider than the tile: every texel once
    vec2 r = vec2(-1e30);
    for (int y = x0.y; y <= min(x1.y, x0.y + 2); ++y)
        for (int x = x0.x; x <= min(x1.x, x0.x + 2); ++x) {
            // Repeat (GLSL's % is undefined for negative operands).
            ivec2 p = ivec2(x, y) - sl * ivec2(floor(vec2(x, y) / vec2(sl)));
            r = max(r, texelFetch(heightRange, p, level).rg);
        }
    return max(r.x + r.y, 0.0); // max - min
}

// World units per unit of h along N: |height_scale| times the model's largest scale.
float rangeScale() {
    mat3 m = mat3(draw.model);
    return abs(draw.technique.x) * max(length(m[0]), max(length(m[1]), length(m[2])));
}

float rangeOverUv(vec2 a, vec2 b, vec2 c, vec2 d) {
    mat2 t = heightTransform();
    vec2 sa = t * a, sb = t * b, sc = t * c, sd = t * d;
    return heightRangeOver(min(min(sa, sb), min(sc, sd)), max(max(sa, sb), max(sc, sd)));
}

float rangeLevel(float e0, float e1, vec3 at, float scale) {
    float d = max(distance(frame.cameraPosition.xyz, at), 1e-6);
    float over = e0 * scale / d; // the flat bound on screen over tess_error_pixels
    if (over <= 1.0) return 1.0;
    float a = clamp(log2(e0 / max(e1, 1e-20)), 0.5, 1.0);
    return clamp(pow(over, 1.0 / a), 1.0, MAX_LEVEL);
}

float edgeRangeLevel(vec2 a, vec2 b, vec3 pa, vec3 pb, float scale) {
    vec2 m = mix(a, b, 0.5);
    float k = rangeScale();
    float e0 = k * rangeOverUv(a, b, a, b);
    float e1 = k * max(rangeOverUv(a, m, a, m), rangeOverUv(m, b, m, b));
    return rangeLevel(e0, e1, 0.5 * (pa + pb), scale);
}

float innerRangeLevel(vec2 c00, vec2 c11, vec3 centre, float scale) {
    vec2 c10 = vec2(c11.x, c00.y), c01 = vec2(c00.x, c11.y), m = 0.5 * (c00 + c11);
    float k = rangeScale();
    float e0 = k * rangeOverUv(c00, c10, c01, c11);
    float e1 = 0.0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            vec2 lo = mix(c00, m, vec2(i, j)), hi = mix(m, c11, vec2(i, j));
            e1 = max(e1, rangeOverUv(lo, hi, lo, hi));
        }
    return rangeLevel(e0, k * e1, centre, scale);
}

bool outsideFrustum(vec3 centre, float radius) {
    mat4 m = clipFromWorld(SHADOW);
    vec4 r0 = vec4(m[0][0], m[1][0], m[2][0], m[3][0]);
    vec4 r1 = vec4(m[0][1], m[1][1], m[2][1], m[3][1]);
    vec4 r2 = vec4(m[0][2], m[1][2], m[2][2], m[3][2]);
    vec4 r3 = vec4(m[0][3], m[1][3], m[2][3], m[3][3]);
    // Vulkan clip space: -w <= x, y <= w, 0 <= z <= w (Gribb and Hartmann's planes).
    vec4 planes[6] = vec4[6](r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2);
    for (int i = 0; i < 6; ++i)
        if (dot(planes[i].xyz, centre) + planes[i].w < -radius * length(planes[i].xyz))
            return true;
    return false;
}

// Back-facing everywhere, in object space. At a point P~ = P + F N of the patch with normal
// N~ = N + t (t tangent to the undisplaced surface, |t| = |grad_S F| <= tan a, the normal's
// largest tilt), the camera E sees the back when
//   dot(N~, E - P~) = dot(N, E - P) - F + dot(t, E - P) <= dot(N, E - P) + Fmax + tan a |E - P|
// is negative. That bound is checked at the corners and the centre with a margin for how
// much it can change inside the patch (radius * (curvature |E - P| + 1 + tan a)). tan a is
// |grad_uv F| / min(|Pu|, |Pv|) (Pu, Pv are orthogonal on these shapes) with 25 % to spare for
// the F Nu terms the formula drops; infinite at the sphere's poles, which are never culled.
bool backFacing(vec2 uvs[5], float radius) {
    vec3 eye = (inverse(draw.model) * vec4(frame.cameraPosition.xyz, 1.0)).xyz;
    mat2 t = heightTransform();
    float gradBound = abs(draw.technique.x) * length(vec4(t[0], t[1])) *
                      heightFieldSlopeBound(HEIGHT);
    float minSpeed = SURFACE == TEXEL_SURFACE_PLANE ? 2.0 : 2.0 * kSurfacePi * 0.3;
    float curvature = SURFACE == TEXEL_SURFACE_PLANE ? 0.0 : (SURFACE == TEXEL_SURFACE_SPHERE ? 1.0 : 1.0 / 0.3);
    SurfaceFrame f[5];
    for (int i = 0; i < 5; ++i) {
        f[i] = analyticFrame(SURFACE, uvs[i]);
        if (SURFACE == TEXEL_SURFACE_SPHERE) minSpeed = min(minSpeed, length(f[i].pu));
    }
    if (SURFACE == TEXEL_SURFACE_SPHERE) minSpeed = min(minSpeed, kSurfacePi);
    if (minSpeed <= 1e-6) return false;
    float tilt = 1.25 * gradBound / minSpeed;
    float fMax = maxHeightOffset();
    for (int i = 0; i < 5; ++i) {
        float away = distance(eye, f[i].p);
        float margin = radius * (curvature * away + 1.0 + tilt);
        if (dot(f[i].n, eye - f[i].p) + fMax + tilt * away >= -margin) return false;
    }
    return true;
}

void main() {
    if (gl_InvocationID != 0) return;
    patchIndex = patchIndexIn[0];
    const ivec2 cells = ivec2(GRID_U, GRID_V);
    ivec2 cell = ivec2(patchIndex % GRID_U, patchIndex / GRID_U);
    vec2 c00 = gridPoint(cell, cells), c10 = gridPoint(cell + ivec2(1, 0), cells);
    vec2 c01 = gridPoint(cell + ivec2(0, 1), cells), c11 = gridPoint(cell + ivec2(1, 1), cells);
    // Corners are shared by four patches: read at one level for all (the finest edges').
    float corners = 1.0 / (float(GRID_U) * (UNIFORM_LEVEL > 0.0 ? UNIFORM_LEVEL : MAX_LEVEL));
    vec3 p00 = surfaceAt(c00, corners), p10 = surfaceAt(c10, corners);
    vec3 p01 = surfaceAt(c01, corners), p11 = surfaceAt(c11, corners);

    if (CULL) {
        // Around the undisplaced centre: the undisplaced corners' farthest, 10 % for the
        // surface's bulge between them, plus the largest displacement in world units.
        vec2 uvc = 0.5 * (c00 + c11);
        vec3 centre = analyticFrame(SURFACE, uvc).p;
        float radius = 0.0;
        vec2 uvs[5] = vec2[5](c00, c10, c01, c11, uvc);
        for (int i = 0; i < 4; ++i)
            radius = max(radius, distance(centre, analyticFrame(SURFACE, uvs[i]).p));
        radius *= 1.1;
        mat3 m = mat3(draw.model);
        float scale = max(length(m[0]), max(length(m[1]), length(m[2])));
        bool cull = outsideFrustum(toWorld(centre), scale * (radius + maxHeightOffset()));
        // A height image's or solid height's slopes are not bounded here: no back-patch
        // culling then.
        if (CULL_BACK && !SHADOW && HEIGHT != TEXEL_HEIGHT_IMAGE && HEIGHT != TEXEL_HEIGHT_SOLID &&
            !cull)
            cull = backFacing(uvs, radius);
        if (cull) {
            gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = 0.0;
            gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = 0.0;
            gl_TessLevelInner[0] = gl_TessLevelInner[1] = 0.0;
            return;
        }
    }
    // Outer levels of a quad: 0 the edge u = 0, 1 v = 0, 2 u = 1, 3 v = 1 (of the domain,
    // which the evaluation shader maps onto the cell's u, v).
    // Edges are always walked from the lower grid point to the higher, so a shared edge is
    // the same call from both patches.
    vec4 outer;
    float inside = 1.0;
    if (UNIFORM_LEVEL > 0.0) {
        outer = vec4(UNIFORM_LEVEL);
    } else if (ERROR_LEVELS) {
        float k = levelScale();
        float spacing = 0.25 / float(GRID_U); // the samples'
        outer = vec4(edgeErrorLevel(c00, c01, p00, p01, k, spacing),
                     edgeErrorLevel(c00, c10, p00, p10, k, spacing),
                     edgeErrorLevel(c10, c11, p10, p11, k, spacing),
                     edgeErrorLevel(c01, c11, p01, p11, k, spacing));
        inside = innerErrorLevel(c00, c11, p00, p10, p01, p11, k, spacing);
        if (RANGE_LEVELS) { // the bound, or the shape's own curvature where that needs more
            outer = max(outer, vec4(edgeRangeLevel(c00, c01, p00, p01, k),
                                    edgeRangeLevel(c00, c10, p00, p10, k),
                                    edgeRangeLevel(c10, c11, p10, p11, k),
                                    edgeRangeLevel(c01, c11, p01, p11, k)));
            inside = max(inside, innerRangeLevel(c00, c11, 0.25 * (p00 + p10 + p01 + p11), k));
        }
    } else {
        float k = levelScale();
        outer = vec4(edgeLevel(p00, p01, k), edgeLevel(p00, p10, k), edgeLevel(p10, p11, k),
                     edgeLevel(p01, p11, k));
    }
    gl_TessLevelOuter[0] = outer.x;
    gl_TessLevelOuter[1] = outer.y;
    gl_TessLevelOuter[2] = outer.z;
    gl_TessLevelOuter[3] = outer.w;
    gl_TessLevelInner[0] = max(inside, max(outer.y, outer.w)); // along u
    gl_TessLevelInner[1] = max(inside, max(outer.x, outer.z)); // along v
}
