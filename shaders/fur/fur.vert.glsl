#version 460
#extension GL_GOOGLE_include_directive : require
// Fur shells (Lengyel et al. 2001): instance i of the draw is shell s = i + first shell
// (draw.technique.w; 0 is the base surface), the mesh moved to height h = s / N of the fur
// (N = draw.technique.y shells) along the strands' curve, strand_curve.inc's
//   P(h) = P + fur_length (h n + g h^k d),  d = world down in object space,
// out along the normal and pulled down by gravity. The strand's tangent is dP/dh (Kajiya-Kay's
// T). Every shell keeps the base vertex's uv, so a strand bends with its shells.
// Variants: plain (the view's camera; with SHADING 0 the lighting terms too); CASTER=1 (the
// shadow map's layer draw.shading.w, every draw.color.w-th shell); FIN=1 (the base surface for
// fin.geom.glsl, with each vertex's index).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"
#include "kajiya_kay.inc"
#include "strand_curve.inc"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUV;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 objectPosition; // the base surface's, for the material's mapping
layout(location = 3) out vec3 objectNormal;
layout(location = 4) out vec3 worldNormal;   // the base surface's
layout(location = 5) out vec3 strandTangent; // world, unit
layout(location = 6) flat out float height;  // h in [0, 1]
// SHADING 0: every light's Kajiya-Kay terms (kajiya_kay.inc), interpolated.
layout(location = 7) out vec4 lightTerms[2];
#ifdef FIN
layout(location = 9) flat out int vertexId; // fin.geom.glsl draws each edge once by it
#endif
// Each directional light's shadow-map clip position (fur_lighting.inc): per vertex, as the
// light's projection is affine, so the fragments interpolate it exactly instead of each
// multiplying by a matrix picked from a uniform array by a run-time index (llvmpipe gathers
// such an index lane by lane: it was most of a shadowed fur frame).
layout(location = 10) out vec4 lightClip[TEXEL_MAX_LIGHTS];
layout(constant_id = 64) const bool FUR_SHADOWS = true; // lighting.glsl's TEXEL_SHADOWS

void main() {
#ifdef CASTER
    // The shadow map takes every draw.color.w-th shell (fur_shadow_shells of them).
    int shell = int(draw.technique.w) + gl_InstanceIndex * int(draw.color.w);
#else
    int shell = gl_InstanceIndex + int(draw.technique.w);
#endif
    float h = float(shell) / draw.technique.y;
    mat3 m = mat3(draw.model);
    vec3 n = normalize(inNormal);
    vec3 down = furDown(m);
    vec3 p = inPosition + furOffset(n, down, h);
    vec3 t = furTangent(n, down, h);
    vec4 world = draw.model * vec4(p, 1.0);
    worldPosition = world.xyz;
    uv = inUV;
    objectPosition = inPosition;
    objectNormal = inNormal;
    worldNormal = transpose(inverse(m)) * inNormal;
    strandTangent = normalize(m * t);
    height = h;
#ifdef FIN
    vertexId = gl_VertexIndex;
#endif
#ifdef CASTER
    gl_Position = frame.shadowLayerViewProj[int(draw.shading.w)] * world;
#else
    gl_Position = frame.viewProj * world;
    for (int i = 0; i < TEXEL_MAX_LIGHTS; ++i)
        lightClip[i] = vec4(0.0);
    if (FUR_SHADOWS)
        for (int i = 0; i < furLightCount(); ++i) {
            vec4 s = frame.shadow[i];
            if (s.x >= 0.0 && s.w == 0.0)
                lightClip[i] = frame.shadowLayerViewProj[int(s.x)] * world;
        }
    lightTerms[0] = lightTerms[1] = vec4(0.0);
    // The base surface (shell 0) has no strand direction: its normal stands in for the roots.
    if (SHADING == 0)
        kajiyaKayAll(world.xyz, shell == 0 ? normalize(worldNormal) : strandTangent,
                     normalize(worldNormal), h, lightTerms);
#endif
}
