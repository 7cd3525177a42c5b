// The fur's lighting in a fragment shader (shells and fins): Kajiya-Kay's terms (kajiya_kay.inc,
// interpolated from the vertices or evaluated here) times each light's radiance and shadow-map
// visibility, plus ambient, ao-darkened. Needs lighting.glsl.
#ifndef TEXEL_FUR_LIGHTING_INC
#define TEXEL_FUR_LIGHTING_INC
#include "kajiya_kay.inc"

// SHADOW_FILTER 0: one bilinear comparison of the shadow map per pixel (the shells are many
// layers; lighting.glsl's PCF grid on each costs more than the rest of the fur, BENCHMARKS.md
// "Fur"); 1: the light's PCF, as every opaque technique reads it.
layout(constant_id = 11) const int SHADOW_FILTER = 0;

// lighting.glsl's shadowVisibility with one tap: its layer choice (shadowLayerOf: a point
// light's cube face per pixel), no PCF grid and no receiver-plane bias (one tap needs none).
// With FUR_VERTEX_LIGHT_CLIP the includer has `lightClip`, each directional light's clip
// position from the vertices (fur.vert.glsl); else (fins, point lights) it is computed here.
float furShadowSingle(int i, vec3 position) {
    if (!TEXEL_SHADOWS) return 1.0;
    vec4 s = frame.shadow[i];
    if (s.x < 0.0) return 1.0;
    int layer = shadowLayerOf(s, i, position);
    vec4 clip;
#ifdef FUR_VERTEX_LIGHT_CLIP
    if (s.w == 0.0) {
        clip = lightClip[i];
    } else
#endif
    {
        clip = frame.shadowLayerViewProj[layer] * vec4(position, 1.0);
    }
    vec3 map = vec3(clip.xy / clip.w * 0.5 + 0.5, clip.z / clip.w);
    return texture(shadowMaps, vec4(map.xy, float(layer), map.z));
}

// `vertexTerms`: kajiya_kay.inc's terms from the vertices (SHADING 0).
vec3 furLighting(vec3 albedo, vec3 position, vec3 t, vec3 n, float h, vec4 vertexTerms[2]) {
    vec3 result = draw.shading.x * albedo * furOcclusion(h);
    for (int i = 0; i < furLightCount(); ++i) {
        float visibility =
            SHADOW_FILTER == 0 ? furShadowSingle(i, position) : shadowVisibility(i, position);
        // if/else, not a ternary: Mesa 22.3 miscompiles a specialization-constant ternary over
        // vectors (LAVAPIPE.md).
        vec2 terms;
        if (SHADING == 0)
            terms = (i & 1) == 0 ? vertexTerms[i >> 1].xy : vertexTerms[i >> 1].zw;
        else
            terms = kajiyaKayTerms(i, position, t, n, h);
        result += frame.lightColor[i].rgb * visibility * (albedo * terms.x + vec3(terms.y));
    }
    return result;
}

#endif
