// Kajiya & Kay (1989) lighting of a strand with unit tangent T (fur.vert.glsl's dP/dh):
//   diffuse   albedo sin(T, L)
//   specular  specular (sin(T, L) sin(T, E) - (T.L)(T.E))^shininess, the cosine of the angle
//             between E and the cone of directions a thin cylinder reflects L into (a mirror
//             cylinder keeps the tangential component: reflected R has R.T = -L.T); E, L point
//             to the eye and the light.
// Self-shadowing, as in the lecture's "加入阴影": ambient occlusion darkening toward the root,
// ao = mix(1 - AO, 1, h); the light reaching height h attenuated by the fur above it along L,
// exp(-SELF_SHADOW (1 - h) / max(N.L, 0.05)) (Beer-Lambert through the layer left above, whose
// path grows as 1 / N.L); no light where N.L <= 0 (the body is in the way). The frame's shadow
// maps (which hold the fur's shells, alpha-tested) multiply each light in the fragment shader.
// SHADING 0: the terms per vertex, interpolated over the shell (T, L and E vary smoothly across
// it; llvmpipe pays per fragment for every transcendental); 1: per pixel.
// Needs frame.glsl (with TEXEL_DRAW_TECHNIQUE_VEC4).
#ifndef TEXEL_FUR_KAJIYA_KAY_INC
#define TEXEL_FUR_KAJIYA_KAY_INC

layout(constant_id = 5) const float AO = 0.6;
layout(constant_id = 7) const float SELF_SHADOW = 0.0;
layout(constant_id = 10) const int SHADING = 0;
#ifndef TEXEL_LIGHTING_GLSL
// lighting.glsl's (the scene's light count, FrameVariant::lights), for the vertex shader.
layout(constant_id = 65) const int TEXEL_LIGHTS = -1;
#endif

// The light loops' bound: a constant, so llvmpipe unrolls them, each light's slot a constant
// index (no run-time indexing of the light terms or the shadow clip positions).
int furLightCount() {
    return TEXEL_LIGHTS >= 0 ? TEXEL_LIGHTS : frame.lightCount.x;
}

float furOcclusion(float h) {
    return mix(1.0 - AO, 1.0, h);
}

// Light i's terms at `position`: x the diffuse factor (ao sin(T, L)), y the specular, both
// times the transmittance and a point light's inverse-square falloff; radiance and shadow-map
// visibility are the caller's.
vec2 kajiyaKayTerms(int i, vec3 position, vec3 t, vec3 n, float h) {
    vec3 e = normalize(frame.cameraPosition.xyz - position);
    vec3 l;
    float falloff = 1.0;
    if (frame.lightVector[i].w == 0.0) {
        l = normalize(-frame.lightVector[i].xyz);
    } else {
        vec3 d = frame.lightVector[i].xyz - position;
        l = normalize(d);
        falloff = 1.0 / max(dot(d, d), 1e-4);
    }
    float nl = dot(n, l);
    if (nl <= 0.0) return vec2(0.0);
    float transmittance = exp(-SELF_SHADOW * (1.0 - h) / max(nl, 0.05));
    float tl = dot(t, l), te = dot(t, e);
    float sinL = sqrt(max(1.0 - tl * tl, 0.0)), sinE = sqrt(max(1.0 - te * te, 0.0));
    float spec = draw.shading.y * pow(max(sinL * sinE - tl * te, 0.0), draw.shading.z);
    return falloff * transmittance * vec2(furOcclusion(h) * sinL, spec);
}

// Every light's terms, two lights a vec4 (TEXEL_MAX_LIGHTS = 4).
void kajiyaKayAll(vec3 position, vec3 t, vec3 n, float h, out vec4 terms[2]) {
    terms[0] = terms[1] = vec4(0.0);
    for (int i = 0; i < furLightCount(); ++i) {
        vec2 v = kajiyaKayTerms(i, position, t, n, h);
        if ((i & 1) == 0)
            terms[i >> 1].xy = v;
        else
            terms[i >> 1].zw = v;
    }
}

#endif
