#version 460
#extension GL_GOOGLE_include_directive : require
// Parallax and relief mapping: the fragment's view ray is followed into the height field
// below the mesh's surface and the surface is shaded where the ray meets it. The field is the
// one bump and displacement use: the surface moved F = height_scale * (h + height_bias) along
// its outward normal N (object units), so the relief spans the slab F in
// [height_scale * height_bias, height_scale * (1 + height_bias)] around the mesh.
//
// In the tangent plane at the fragment (object space, T along Pu, B along Pv), the ray from the
// eye through the fragment's point P0 is P(z) = P0 + d z / (d . N) at height z above the mesh
// (d = P0 - eye), and its texture coordinate s(z) = s0 + k z with
//   k = uv_transform * (d . Pu / |Pu|^2, d . Pv / |Pv|^2) / (d . N)
// (ds per unit of height; d . N < 0 on the front side). The methods (METHOD):
//   0 parallax          Kaneko et al. 2001: one lookup, s = s0 + F(s0) k.
//   1 parallax-limited  Welsh 2004, offset limiting: s = s0 + F(s0) k |d . N| / |d| (the
//                       offset no longer grows without bound at grazing angles).
//   2 steep             McGuire & McGuire 2005: STEPS layers from the slab's top down; the first
//                       sample under the surface.
//   3 pom               Tatarchuk 2006: the same linear search with mix(STEPS, MIN_STEPS,
//                       |cos view|) layers (more at grazing angles), then the intersection of
//                       the segment between the last two samples with the linear interpolation
//                       of the field between them (secant); beyond the mip level LOD_FADE it
//                       fades to plain normal mapping (no offset) over one level; REFINE
//                       (pom_refine) false-position steps after the secant.
//   4 relief            Policarpo, Oliveira & Comba 2005: linear search of STEPS layers, then
//                       REFINE halvings of the last step (binary search). ACCEL 1: the search
//                       skips empty space down a max-mip quadtree instead (relief_quadtree.inc).
// Texture gradients are those of s0, taken once before the march (implicit derivatives inside a
// loop that stops per pixel are undefined): the height is read at the one level they give
// (textureLod at footprintLod), the colour and normal map with textureGrad.
// The shading normal is bump's (the lecture's N~ from the field's gradient) at the hit, or a
// tangent-space normal map's there (read as the normal technique reads it). Lighting and the
// shadow lookup use the mesh's point (the shadow maps hold the mesh, not the relief), or the
// hit's with DEPTH_WRITE or SILHOUETTE (the shadow maps then hold the relief).
// Specialization constants (one pipeline per combination used):
//   SURFACE  TEXEL_SURFACE_* (0 mesh tangent frame, 1 plane, 2 sphere, 3 torus, 5 cylinder side)
//   HEIGHT   TEXEL_HEIGHT_*; the base colour is the material module's (surface_material.glsl)
//            at the hit, with s0's derivatives
//   VIEW     0 lit, 1 world normal as colour, 2 hit: (s - s0, z, 1), 3 albedo at the hit, unlit,
//            4 shadow: (self-shadow visibility of light 0, 0, 0, 1)
//   DEPTH_MAP the image holds depth (1 - h), Policarpo's convention, instead of height
// Built in three variants (shaders/CMakeLists.txt): plain; DEPTH_WRITE, which writes the hit's
// depth to gl_FragDepth (depth correction: the relief meets other geometry where it really is)
// and is then lit and shadowed at the hit; SHADOW_CASTER, depth only, the ray the light's
// (parallax.vert.glsl), writing the hit's depth in the shadow map with the rasterizer's depth
// bias carried over, so the relief casts its own shadow.
//   NORMAL_MAP 0 the normal from the height field, 1 a normal map with OpenGL green (up the
//            image), 2 with DirectX green (down the image)
//   SHADOW   self-shadowing (pom, relief): 0 none; 1 hard, the ray from the hit toward each
//            light marched in SHADOW_STEPS steps to the slab's top, occluded if any sample is
//            under the field; 2 soft (Tatarchuk 2006): 1 - the largest (F - z) / (SOFTNESS t)
//            over the samples, t the distance travelled in the tangent plane (a blocker's
//            penumbra widens with distance)
//   SILHOUETTE 0: the ray in the fragment's tangent plane, the mesh's outline;
//            TEXEL_SURFACE_SPHERE, _CYLINDER or _TORUS (parallax_silhouette = "exact",
//            steep/pom/relief on the built-in sphere, the cylinder's side or the torus): the ray
//            marched through the curved shell of the relief (curved_shell.inc), the fragment
//            discarded where it leaves the shell without meeting the field, so the relief has
//            its own outline (and, in the caster, shadow)
//   ACCEL    relief's search: 0 linear + binary; 1 the max-mip quadtree (relief_quadtree.inc,
//            binding 8), at most QUADTREE_STEPS nodes per ray. pom's: 0 from the slab's top;
//            1 (pom_accel = "max") from the last layer above the max-mip bound of the ray's
//            path (pomFirstLayer), the same hit in fewer taps
#define TEXEL_DRAW_TECHNIQUE_VEC4
#define TEXEL_LIGHT_VISIBILITY selfShadow
float selfShadow(int light, vec3 l);
#include "height_fields.glsl"
#include "lighting.glsl"
#include "mesh_frame.glsl"
#include "surface_material.glsl"

layout(constant_id = 0) const int SURFACE = 0;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;
layout(constant_id = 3) const int VIEW = 0;
layout(constant_id = 5) const int METHOD = 3;
layout(constant_id = 6) const int STEPS = 32;
layout(constant_id = 7) const int MIN_STEPS = 8;
layout(constant_id = 8) const int REFINE = 6;
layout(constant_id = 9) const bool DEPTH_MAP = false;
layout(constant_id = 10) const float LOD_FADE = 6.0;
layout(constant_id = 11) const int NORMAL_MAP = 0;
layout(constant_id = 12) const int SHADOW = 0;
layout(constant_id = 13) const int SHADOW_STEPS = 16;
layout(constant_id = 14) const float SOFTNESS = 0.5;
layout(constant_id = 15) const int SILHOUETTE = 0;
layout(constant_id = 16) const int ACCEL = 0;

#define METHOD_PARALLAX 0
#define METHOD_LIMITED 1
#define METHOD_STEEP 2
#define METHOD_POM 3
#define METHOD_RELIEF 4

layout(set = 0, binding = 6) uniform sampler2D heightMap; // HEIGHT == TEXEL_HEIGHT_IMAGE
layout(set = 0, binding = 7) uniform sampler2D normalMap; // NORMAL_MAP > 0: n_t * 0.5 + 0.5

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec4 objectTangent;
layout(location = 5) flat in vec3 objectEye;
#ifdef SHADOW_CASTER
layout(location = 6) flat in vec3 objectRay; // a directional light's direction, else 0
#else
layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display
#endif

// The mip level the footprint of s0 reads from the height image; a built-in function counts as
// a 256^2 image (for the fade only).
float footprintLod(vec2 dsdx, vec2 dsdy) {
    vec2 size = HEIGHT == TEXEL_HEIGHT_IMAGE ? vec2(textureSize(heightMap, 0)) : vec2(256.0);
    float rho = max(length(dsdx * size), length(dsdy * size));
    return log2(max(rho, 1e-8));
}

// The field's h in [0, 1] (height, whatever the file stores). Every sample of one ray has s0's
// gradients, so one level, the one textureGrad would take from them (the spec's
// lambda = log2(rho_max)), serves them all: textureLod at footprintLod, which the compiler
// hoists out of the march, instead of textureGrad's per-sample level (issue 24: cheaper on
// llvmpipe, the same level).
float fieldHAt(vec2 s, float lod) {
    float h = HEIGHT == TEXEL_HEIGHT_IMAGE ? textureLod(heightMap, s, lod).r
                                           : heightFieldValue(HEIGHT, s);
    return DEPTH_MAP && HEIGHT == TEXEL_HEIGHT_IMAGE ? 1.0 - h : h;
}

// F(s) in object units, at mip level `lod` (images).
float fieldFAt(vec2 s, float lod) {
    return draw.technique.x * (fieldHAt(s, lod) + draw.technique.y);
}

// F(s) at the footprint's level.
float fieldF(vec2 s, vec2 dsdx, vec2 dsdy) { return fieldFAt(s, footprintLod(dsdx, dsdy)); }

// dh/ds at the hit (images: central differences at the level the footprint reads).
vec2 fieldGradient(vec2 s, float lod) {
    if (HEIGHT != TEXEL_HEIGHT_IMAGE) return heightFieldGradient(HEIGHT, s);
    vec2 g = imageHeightGradient(heightMap, s, lod);
    return DEPTH_MAP ? -g : g;
}

struct Hit {
    vec2 s;
    float z;
};

// What selfShadow() needs from main(): the hit, the tangent frame, s's gradients and the world
// -> object map of directions.
Hit gHit;
vec3 gPu, gPv, gN, gObjectHit;
mat2 gT;
mat3 gWorldToObject;
vec2 gDsdx, gDsdy;
bool gTraced = false;

#include "curved_shell.inc"

// The linear search shared by steep, pom and relief: `layers` steps from the slab's top to its
// bottom, the first `first` of them skipped (they are known to be above the field). Returns the
// first sample at or under the surface in `hit` and the one before it (above) in `above` (equal
// to `hit` when the ray meets the field at its first sample).
void linearSearch(vec2 s0, vec2 k, int layers, int first, float lod, out Hit hit, out Hit above,
                  out float fHit, out float fAbove) {
    float top = draw.technique.x * (1.0 + draw.technique.y);
    float dz = draw.technique.x / float(layers);
    float z0 = top - dz * float(first);
    Hit h = Hit(s0 + k * z0, z0);
    float f = fieldFAt(h.s, lod);
    above = h;
    fAbove = f;
    // The bottom layer is always at or under the field: at most layers + 1 samples.
    for (int i = first; i < layers && h.z > f; ++i) {
        above = h;
        fAbove = f;
        h.z -= dz;
        h.s -= k * dz;
        f = fieldFAt(h.s, lod);
    }
    hit = h;
    fHit = f;
}

#include "relief_quadtree.inc"

// pom_accel = "max" (ACCEL 1 with pom; Tevs et al. 2008's maximum mipmaps, used here only to
// start the search): the layers of pom's linear search that lie above a bound on every height
// its samples can read are misses, so the search starts at the last of them and finds exactly
// the hit (and the sample before it) of the full search, in fewer taps. The bound: the
// max-mip chain (relief_quadtree.inc's heightMax; level 0 holds each cell's corner texels) over
// the cells the ray's path through the slab passes, widened by the footprint of a trilinear
// read at `lod` (a bilinear tap at level l reads level-0 texels up to 2^(l+1) away; the march
// reads levels floor(lod) and the one above), at the level where that box spans at most 2 x 2
// nodes: four texelFetches. Returns the first layer to read.
int pomFirstLayer(vec2 s0, vec2 k, int layers, float lod) {
    float scale = draw.technique.x, bias = draw.technique.y;
    float top = scale * (1.0 + bias), bottom = scale * bias;
    ivec2 size0 = textureSize(heightMax, 0);
    vec2 n0 = vec2(size0);
    int maxLevel = textureQueryLevels(heightMax) - 1;
    float offset = HEIGHT == TEXEL_HEIGHT_IMAGE ? 0.5 : 0.0;
    vec2 base = s0 - floor(s0);
    vec2 pTop = (base + k * top) * n0 - offset, pBottom = (base + k * bottom) * n0 - offset;
    // Two texels more for the box chain's odd sizes (its texels then average 3 a side).
    float r = exp2(floor(max(lod, 0.0)) + 2.0) + 2.0;
    vec2 lo = min(pTop, pBottom) - r, hi = max(pTop, pBottom) + r;
    float width = max(hi.x - lo.x, hi.y - lo.y);
    int level = clamp(int(ceil(log2(width))), 0, maxLevel);
    ivec2 sizeL = max(size0 >> level, ivec2(1));
    vec2 perCell = vec2(sizeL) / n0;
    vec2 node = floor(lo * perCell);
    float hMax = 0.0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            vec2 n = node + vec2(x, y);
            ivec2 texel = ivec2(n - vec2(sizeL) * floor(n / vec2(sizeL))); // repeat
            vec4 h = texelFetch(heightMax, texel, level);
            hMax = max(hMax, max(max(h.r, h.g), max(h.b, h.a)));
        }
    // A built-in function is marched itself, not its corners' interpolation: within a cell it
    // exceeds its nearest corner by at most its slope bound times the distance (half a diagonal).
    if (HEIGHT != TEXEL_HEIGHT_IMAGE) hMax += heightFieldSlopeBound(HEIGHT) * 0.71 / n0.x;
    // Layer i is at top - i dz; the last one strictly above the bound is a miss read as the
    // sample before the hit.
    float dz = scale / float(layers);
    float above = (top - scale * (hMax + bias)) / dz;
    return clamp(int(ceil(above)) - 1, 0, layers);
}

Hit march(vec2 s0, vec2 k, float cosView, vec2 dsdx, vec2 dsdy) {
    if (METHOD == METHOD_RELIEF && ACCEL == 1) return quadtreeSearch(s0, k);
    if (METHOD == METHOD_PARALLAX || METHOD == METHOD_LIMITED) {
        float f0 = fieldF(s0, dsdx, dsdy);
        float limit = METHOD == METHOD_LIMITED ? cosView : 1.0;
        return Hit(s0 + k * f0 * limit, f0);
    }
    int layers = STEPS;
    if (METHOD == METHOD_POM) layers = int(mix(float(STEPS), float(MIN_STEPS), cosView) + 0.5);
    layers = max(layers, 1);
    float lod = footprintLod(dsdx, dsdy);
    int first = METHOD == METHOD_POM && ACCEL == 1 ? pomFirstLayer(s0, k, layers, lod) : 0;
    float searchLod = lod;
    Hit hit, above;
    float fHit, fAbove;
    linearSearch(s0, k, layers, first, searchLod, hit, above, fHit, fAbove);
    if (METHOD == METHOD_STEEP) return hit;
    if (METHOD == METHOD_POM) {
        // Where the ray's height minus the field, linear between the two samples, is 0.
        float a = above.z - fAbove, b = hit.z - fHit; // a > 0 >= b (or the same sample)
        float w = a - b > 0.0 ? a / (a - b) : 1.0;
        Hit x = Hit(mix(above.s, hit.s, w), mix(above.z, hit.z, w));
        // pom_refine (REFINE): false position, the secant's point read and the end on its side
        // of the crossing replaced, so the interval keeps bracketing it.
        for (int i = 0; i < REFINE; ++i) {
            float c = x.z - fieldF(x.s, dsdx, dsdy);
            if (c > 0.0) {
                above = x;
                a = c;
            } else {
                hit = x;
                b = c;
            }
            w = a - b > 0.0 ? a / (a - b) : 1.0;
            x = Hit(mix(above.s, hit.s, w), mix(above.z, hit.z, w));
        }
        return x;
    }
    // Relief: halve [above, hit] REFINE times, keeping the ray above at one end, under at the
    // other; the answer is the middle of the last interval.
    for (int i = 0; i < REFINE; ++i) {
        Hit mid = Hit(0.5 * (above.s + hit.s), 0.5 * (above.z + hit.z));
        if (mid.z <= fieldF(mid.s, dsdx, dsdy))
            hit = mid;
        else
            above = mid;
    }
    return Hit(0.5 * (above.s + hit.s), 0.5 * (above.z + hit.z));
}

// The light's visibility from the hit through the height field (SHADOW), `l` the world
// direction to the light.
float selfShadow(int light, vec3 l) {
    if (SHADOW == 0 || !gTraced) return 1.0;
    vec3 lo = gWorldToObject * l;
    float ln = dot(lo, gN);
    if (ln <= 0.0) return 0.0; // the light is under the tangent plane
    // s per unit of height along the ray up toward the light.
    vec2 k = gT * vec2(dot(lo, gPu) / dot(gPu, gPu), dot(lo, gPv) / dot(gPv, gPv)) / ln;
    float top = draw.technique.x * (1.0 + draw.technique.y);
    // The quadtree's hit is on the level-0 surface; the march below reads the footprint's
    // trilinear field, which lies above it in a minified groove: start on that field, or the
    // hit shadows itself (dark speckles in the distance).
    float z0 = METHOD == METHOD_RELIEF && ACCEL == 1
                   ? max(gHit.z, fieldF(gHit.s, gDsdx, gDsdy))
                   : gHit.z;
    float dz = (top - z0) / float(SHADOW_STEPS);
    if (dz <= 0.0) return 1.0;
    // Tangent-plane distance per unit of height (object units), for the soft penumbra.
    float along = length(lo - ln * gN) / ln;
    float worst = 0.0;
    for (int i = 1; i <= SHADOW_STEPS; ++i) {
        float z = z0 + dz * float(i);
        float above = fieldF(gHit.s + k * (dz * float(i)), gDsdx, gDsdy) - z;
        if (SHADOW == 1) {
            // A hair of tolerance: the hit itself is only as exact as the method.
            if (above > 1e-4 * draw.technique.x) return 0.0;
        } else {
            worst = max(worst, above / (SOFTNESS * max(along * dz * float(i), 1e-6)));
        }
    }
    return SHADOW == 1 ? 1.0 : 1.0 - clamp(worst, 0.0, 1.0);
}

// The base colour at the hit: the material module's texture at s (uv mapping; s already
// tiled and offset), with s0's derivatives (implicit ones after the march are undefined).
// A solid texture is read at the hit's object point `objectHit` (P0 + d z / (d . N): the march's
// hit, at height z above the tangent plane, mapped back to object space through the tangent
// frame; the shell's own point with SILHOUETTE), so it lies in the relief, not on the mesh;
// with solid_space = "uv" at (s, 0), the slice a baked height over uv holds
// (passes/procedural/procedural_height.h).
vec3 albedo(vec2 s, vec3 objectHit, vec2 dsdx, vec2 dsdy) {
    if (MATERIAL_SOLID != TEXEL_SOLID_NONE) {
        // if/else, not a ternary over vectors of a constant (miscompiled: LAVAPIPE.md).
        vec3 x = objectHit;
        if ((MATERIAL_SOLID & TEXEL_SOLID_AT_UV) != 0) x = vec3(s, 0.0);
        return materialSolidAt(x);
    }
    return materialTextureAt(s, dsdx, dsdy, false, worldPosition);
}


void main() {
    // SILHOUETTE: the shapes are closed, so a ray that meets a back face met a front face just
    // before it (the same tube crossing, on the torus), whose march decides (a hit is nearer
    // than the back face, a miss discards both): back faces (the cylinder's caps seen from
    // inside too) are dropped before any work. The whole quad is one primitive's, so
    // derivatives stay defined.
    if (SILHOUETTE != 0 && !gl_FrontFacing) discard;
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw); // R(uv_rotate) diag(uv_scale)
    vec2 s0 = t * uv;
    vec2 dsdx = dFdx(s0), dsdy = dFdy(s0);
    float lod = HEIGHT == TEXEL_HEIGHT_IMAGE ? textureQueryLod(heightMap, s0).x : 0.0;
    SurfaceFrame f;
    if (SURFACE == TEXEL_SURFACE_MESH) {
        f = meshFrame(objectPosition, objectNormal, objectTangent, dFdx(objectPosition),
                      dFdy(objectPosition), dFdx(uv), dFdy(uv));
    } else {
        f = analyticFrame(SURFACE, uv);
    }
    vec3 d = objectPosition - objectEye;
#ifdef SHADOW_CASTER
    if (dot(objectRay, objectRay) > 0.0) d = objectRay;
#endif
    float dn = dot(d, f.n);
    float pu2 = dot(f.pu, f.pu), pv2 = dot(f.pv, f.pv);
    Hit hit = Hit(s0, 0.0);
    // The shell march (SILHOUETTE) on the sphere, torus and cylinder's side (its caps are planes).
    bool shell = SILHOUETTE != 0 &&
                 (SILHOUETTE != TEXEL_SURFACE_CYLINDER || abs(normalize(objectNormal).y) < 0.5);
    // The back side, edge-on views and degenerate frames (a pole) are shaded unmoved.
    bool trace = !shell && dn < -1e-4 * length(d) && pu2 > 0.0 && pv2 > 0.0;
    float fade = METHOD == METHOD_POM ? clamp(footprintLod(dsdx, dsdy) - LOD_FADE, 0.0, 1.0) : 0.0;
    if (trace && fade < 1.0) {
        vec2 k = t * vec2(dot(d, f.pu) / pu2, dot(d, f.pv) / pv2) / dn;
        hit = march(s0, k, -dn / length(d), dsdx, dsdy);
        hit.s = mix(hit.s, s0, fade);
        hit.z = mix(hit.z, 0.0, fade);
    }
    vec3 shellPoint = objectPosition;
    if (shell) {
        // Any side, any angle: the span along the ray is the shell's, not the fragment's. No
        // lod fade (it would move the outline with distance).
        int layers = STEPS;
        if (METHOD == METHOD_POM)
            layers = int(mix(float(STEPS), float(MIN_STEPS), abs(dn) / length(d)) + 0.5);
        ShellHit sh;
        if (!shellMarch(SILHOUETTE, objectPosition, normalize(d), t, max(layers, 1), dsdx, dsdy,
                        sh))
            discard;
        hit = Hit(sh.s, sh.z);
        shellPoint = sh.p;
        f = analyticFrame(SILHOUETTE, sh.uv); // the frame where the ray met the relief
        pu2 = dot(f.pu, f.pu);
        pv2 = dot(f.pv, f.pv);
    }
    gHit = hit;
    gTraced = trace || shell;
    gPu = f.pu;
    gPv = f.pv;
    gN = f.n;
    gT = t;
    gDsdx = dsdx;
    gDsdy = dsdy;
    gWorldToObject = inverse(mat3(draw.model));
    // The hit's point P0 + d z / (d . N).
    vec3 objectHit = trace ? objectPosition + d * (hit.z / dn) : objectPosition;
    if (shell) objectHit = shellPoint;
    vec3 worldHit = (draw.model * vec4(objectHit, 1.0)).xyz;
#ifdef SHADOW_CASTER
    // The light's clip space; gl_FragCoord.z is the mesh's depth plus the pipeline's depth bias,
    // which a written depth would lose: carry it over.
    mat4 lightClip = frame.shadowLayerViewProj[int(draw.technique.z)];
    vec4 meshClip = lightClip * vec4(worldPosition, 1.0), hitClip = lightClip * vec4(worldHit, 1.0);
    gl_FragDepth =
        clamp(hitClip.z / hitClip.w + (gl_FragCoord.z - meshClip.z / meshClip.w), 0.0, 1.0);
    return;
#endif
#ifdef DEPTH_WRITE
    // Projected as the vertex shader projects the mesh.
    vec4 clip = frame.viewProj * vec4(worldHit, 1.0);
    gl_FragDepth = clamp(clip.z / clip.w, 0.0, 1.0);
#endif
    vec3 objectN;
    if (NORMAL_MAP == 0) {
        vec2 g = draw.technique.x * (transpose(t) * fieldGradient(hit.s, lod));
        objectN = perturbedNormal(f, g);
    } else {
        // As shaders/normal/normal.frag.glsl: n = r T + g_v B + b N, a mirrored axis flips.
        vec3 m = normalize(textureGrad(normalMap, hit.s, dsdx, dsdy).rgb * 2.0 - 1.0);
        float alongV = NORMAL_MAP == 1 ? -m.g : m.g;
        vec2 mirror = vec2(t[0][0] < 0.0 ? -1.0 : 1.0, t[1][1] < 0.0 ? -1.0 : 1.0);
        vec3 tu = pu2 > 0.0 ? f.pu / sqrt(pu2) : vec3(0.0);
        vec3 tv = pv2 > 0.0 ? f.pv / sqrt(pv2) : vec3(0.0);
        objectN = mirror.x * m.r * tu + mirror.y * alongV * tv + m.b * f.n;
    }
#ifndef SHADOW_CASTER
    vec3 n = worldNormal(draw.model, objectN);
    if (!gl_FrontFacing) n = -n;
    if (VIEW == 1) {
        outColor = frameOutput(n * 0.5 + 0.5);
    } else if (VIEW == 2) {
        outColor = frameOutput(vec3(hit.s - s0, hit.z));
    } else if (VIEW == 4) {
        vec3 l = frame.lightVector[0].w == 0.0 ? normalize(-frame.lightVector[0].xyz)
                                               : normalize(frame.lightVector[0].xyz - worldPosition);
        outColor = frameOutput(vec3(selfShadow(0, l), 0.0, 0.0));
    } else if (VIEW == 3) {
        outColor = frameOutput(albedo(hit.s, objectHit, dsdx, dsdy) * materialTint());
    } else {
#ifdef DEPTH_WRITE
        // The shadow maps hold the relief (SHADOW_CASTER): lit and shadowed at the hit.
        vec3 litAt = worldHit;
#else
        // At the mesh's point: the shadow maps hold the mesh, which lies above a relief carved
        // below it (height_bias < 0) and would shadow every hit. With SILHOUETTE they hold the
        // relief (which reaches above the inscribed mesh at its top): at the hit.
        vec3 litAt = SILHOUETTE != 0 ? worldHit : worldPosition;
#endif
        outColor = frameOutput(blinnPhong(albedo(hit.s, objectHit, dsdx, dsdy) * materialTint(), litAt, n));
    }
#endif
}
