#version 460
#extension GL_GOOGLE_include_directive : require
// Fur shells' fragments: the strand function (strands.inc) at the shell's height gives the
// coverage (alpha, blended over the shells below), the material module the strand's colour,
// and Kajiya-Kay (kajiya_kay.inc, per vertex or per pixel) its lighting along the strand, each
// light times the frame's shadow map.
// Constants: BASE (the base surface: opaque, h = 0), the strand function's, COORDINATES and
// kajiya_kay.inc's.
// Variants: plain; CASTER=1 (shadow maps: the alpha test only, no colour).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"

layout(constant_id = 0) const bool BASE = false;
layout(constant_id = 13) const bool LOD = false; // fur_lod_distance > 0 (shells only)
#include "strands.inc"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec3 worldNormal;
layout(location = 5) in vec3 strandTangent;
layout(location = 6) flat in float height;
layout(location = 7) in vec4 lightTerms[2];
layout(location = 10) in vec4 lightClip[TEXEL_MAX_LIGHTS]; // fur.vert.glsl

vec2 furCoordinates() {
    return furCoordinates(uv, objectPosition, objectNormal);
}

#ifdef CASTER

void main() {
    // Shell 0 is the base surface, opaque.
    if (height > 0.0 && strandCoverage(furCoordinates() * float(DENSITY), height, 0.0, true) == 0.0)
        discard;
}

#else
#include "lighting.glsl"
#include "surface_material.glsl"

layout(location = 0) out vec4 outColor; // linear HDR radiance, straight alpha

#define FUR_VERTEX_LIGHT_CLIP
#include "fur_lighting.inc"

void main() {
    vec2 c = furCoordinates() * float(DENSITY);
    // The pixel's size in cell widths, from the continuous cell coordinate (its derivatives
    // jump nowhere, unlike the distance to the strand's centre's at cell edges).
    float footprint = max(length(dFdx(c)), length(dFdy(c)));
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    float alpha = BASE ? 1.0 : strandCoverage(c, height, footprint, false);
    // Level of detail (fur_lod_distance): N' < N shells stand for N, each letting through what
    // N / N' of them would, 1 - alpha' = (1 - alpha)^(N / N'), so the stack's transmittance is
    // kept as shells thin out; draw.shading.w = N / N' (1 near). A variant (LOD): llvmpipe
    // pays for a branch's pow on every pixel whether it is taken or not.
    if (LOD) alpha = 1.0 - pow(1.0 - min(alpha, 0.999), draw.shading.w);
    // Most of a shell is empty: llvmpipe skips the rest of a block whose pixels are all
    // discarded. The lighting's shadow lookup still differentiates its map coordinates; a
    // discarded pixel's lane runs on in llvmpipe's SIMD code, so its neighbours' derivatives stay
    // defined there (on hardware, a helper-lane demote would be the portable form).
    if (alpha <= 0.0) discard;
    vec3 n = normalize(worldNormal);
    if (BASE && !gl_FrontFacing) n = -n;
    // The base surface has no strand direction: its normal stands in for the roots.
    vec3 t = BASE ? n : normalize(strandTangent);
    vec3 albedo = materialAlbedo(p) * materialTint();
    vec3 color = furLighting(albedo, worldPosition, t, n, BASE ? 0.0 : height, lightTerms);
    outColor = vec4(color, alpha);
}

#endif
