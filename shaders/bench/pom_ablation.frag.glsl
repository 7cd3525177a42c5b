#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-peer's POM ablation, BENCHMARKS.md "Against the peer"): the
// parallax technique's fragment shader (shaders/parallax/parallax.frag.glsl) cut down to the
// peer's floor (the built-in plane, a height image, pom, a normal map, lit, no shadows or
// silhouettes), with one part of the march or of the shading after it replaced at a time, so
// one run splits "the march" from "the frame" and says what each choice in the march costs.
// The bench substitutes a variant for the built-in shader while it creates a renderer's
// pipelines (engine/render/shader_substitute.h); bindings, push constants, inputs and the
// specialization constants' ids are the technique's. With no macro it is the production path.
// Macros (one variant each, shaders/CMakeLists.txt):
//   NO_MARCH      no march: shaded at s0 (the frame and the shading without the search)
//   LOD0          the march reads level 0 (the peer's textureLod 0; aliases when minified)
//   ROUND_LOD     the march reads the footprint's level rounded to a whole mip (one bilinear
//                 level instead of two)
//   ROUND_SEARCH  the linear search at the rounded level, the false-position steps at the
//                 footprint's own (trilinear) level
//   UNROLL2       two layers per exit test (llvmpipe tests all 8 lanes once per iteration)
//   PEER_MARCH    the peer's loop (parallax.frag's parallaxOcclusionMapping): a step, a read at
//                 level 0, `break` under the field, then one more read of the layer before
//                 and one linear interpolation; texel's float height, texel's units
//   PEER_LOOP     the same loop at texel's footprint level (loop shape alone)
//   PEER_SHADING  after texel's march: the peer's shading (normal map at level 0, its
//                 lighting: ambient 0.2, one light, 0.15 (N.H)^32; no tangent frame; the
//                 colour with implicit derivatives)
//   PEER          PEER_MARCH and PEER_SHADING: the peer's whole shader in texel's frame
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "lighting.glsl"
#include "mesh_frame.glsl"
#include "surface_material.glsl"

layout(constant_id = 3) const int VIEW = 0;
layout(constant_id = 6) const int STEPS = 32;
layout(constant_id = 7) const int MIN_STEPS = 8;
layout(constant_id = 8) const int REFINE = 6;
layout(constant_id = 10) const float LOD_FADE = 6.0;
layout(constant_id = 11) const int NORMAL_MAP = 0;

layout(set = 0, binding = 6) uniform sampler2D heightMap;
layout(set = 0, binding = 7) uniform sampler2D normalMap;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 5) flat in vec3 objectEye;

layout(location = 0) out vec4 outColor;

#ifdef PEER
#define PEER_MARCH
#define PEER_SHADING
#endif
#ifdef PEER_MARCH
#define PEER_LOOP
#define LOD0
#endif

float footprintLod(vec2 dsdx, vec2 dsdy) {
    vec2 size = vec2(textureSize(heightMap, 0));
    return log2(max(max(length(dsdx * size), length(dsdy * size)), 1e-8));
}

float gLevel, gRefineLevel; // the linear search's and the refinement's level, set in main()

float fieldFAt(vec2 s, float lod) {
    return draw.technique.x * (textureLod(heightMap, s, lod).r + draw.technique.y);
}
float fieldF(vec2 s) { return fieldFAt(s, gLevel); }

struct Hit {
    vec2 s;
    float z;
};

// texel's pom (parallax.frag.glsl's linearSearch and the secant), or the peer's loop.
Hit march(vec2 s0, vec2 k, float cosView) {
    int layers = max(int(mix(float(STEPS), float(MIN_STEPS), cosView) + 0.5), 1);
    float top = draw.technique.x * (1.0 + draw.technique.y);
    float dz = draw.technique.x / float(layers);
#ifdef PEER_LOOP
    vec2 s = s0 + k * top;
    float z = top;
    float f = fieldF(s);
    for (int i = 0; i < layers; i++) {
        z -= dz;
        s -= k * dz;
        f = fieldF(s);
        if (f >= z) break;
    }
    vec2 prev = s + k * dz;
    float next = z - f, before = z + dz - fieldF(prev); // the peer's extra read
    float w = before - next > 0.0 ? before / (before - next) : 1.0;
    return Hit(mix(prev, s, w), mix(z + dz, z, w));
#else
    Hit h = Hit(s0 + k * top, top);
    float f = fieldF(h.s);
    Hit above = h;
    float fAbove = f;
#ifdef UNROLL2
    for (int i = 0; i < layers && h.z > f; i += 2) {
        above = h;
        fAbove = f;
        h.z -= dz;
        h.s -= k * dz;
        f = fieldF(h.s);
        if (h.z > f && i + 1 < layers) { // the second layer, kept only where the first missed
            Hit h2 = Hit(h.s - k * dz, h.z - dz);
            float f2 = fieldF(h2.s);
            above = h;
            fAbove = f;
            h = h2;
            f = f2;
        }
    }
#else
    for (int i = 0; i < layers && h.z > f; ++i) {
        above = h;
        fAbove = f;
        h.z -= dz;
        h.s -= k * dz;
        f = fieldF(h.s);
    }
#endif
    float a = above.z - fAbove, b = h.z - f;
    float w = a - b > 0.0 ? a / (a - b) : 1.0;
    Hit x = Hit(mix(above.s, h.s, w), mix(above.z, h.z, w));
    for (int i = 0; i < REFINE; ++i) {
        float c = x.z - fieldFAt(x.s, gRefineLevel);
        if (c > 0.0) {
            above = x;
            a = c;
        } else {
            h = x;
            b = c;
        }
        w = a - b > 0.0 ? a / (a - b) : 1.0;
        x = Hit(mix(above.s, h.s, w), mix(above.z, h.z, w));
    }
    return x;
#endif
}

#include "peer_lighting.inc"

void main() {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    vec2 s0 = t * uv;
    vec2 dsdx = dFdx(s0), dsdy = dFdy(s0);
    SurfaceFrame f = analyticFrame(TEXEL_SURFACE_PLANE, uv);
    vec3 d = objectPosition - objectEye;
    float dn = dot(d, f.n);
    float pu2 = dot(f.pu, f.pu), pv2 = dot(f.pv, f.pv);
    float lod = footprintLod(dsdx, dsdy);
#if defined(LOD0)
    gLevel = 0.0;
#elif defined(ROUND_LOD) || defined(ROUND_SEARCH)
    gLevel = floor(lod + 0.5);
#else
    gLevel = lod;
#endif
#ifdef ROUND_SEARCH
    gRefineLevel = lod;
#else
    gRefineLevel = gLevel;
#endif
    Hit hit = Hit(s0, 0.0);
#ifndef NO_MARCH
    float fade = clamp(lod - LOD_FADE, 0.0, 1.0);
    if (dn < -1e-4 * length(d) && fade < 1.0) {
        vec2 k = t * vec2(dot(d, f.pu) / pu2, dot(d, f.pv) / pv2) / dn;
        hit = march(s0, k, -dn / length(d));
        hit.s = mix(hit.s, s0, fade);
    }
#endif
#ifdef PEER_SHADING
    vec3 m = normalize(textureLod(normalMap, hit.s, 0.0).rgb * 2.0 - 1.0);
    vec3 n = vec3(m.r, m.b, NORMAL_MAP == 1 ? -m.g : m.g);
    vec3 albedo = texture(baseTexture, hit.s).rgb * draw.color.rgb;
    outColor = frameOutput(peerLighting(albedo, n));
#else
    vec3 m = normalize(textureGrad(normalMap, hit.s, dsdx, dsdy).rgb * 2.0 - 1.0);
    float alongV = NORMAL_MAP == 1 ? -m.g : m.g;
    vec2 mirror = vec2(t[0][0] < 0.0 ? -1.0 : 1.0, t[1][1] < 0.0 ? -1.0 : 1.0);
    vec3 objectN = mirror.x * m.r * f.pu / sqrt(pu2) + mirror.y * alongV * f.pv / sqrt(pv2) +
                   m.b * f.n;
    vec3 n = worldNormal(draw.model, objectN);
    if (!gl_FrontFacing) n = -n;
    vec3 albedo = materialTextureAt(hit.s, dsdx, dsdy, false, worldPosition) * draw.color.rgb;
    outColor = frameOutput(blinnPhong(albedo, worldPosition, n));
#endif
}
