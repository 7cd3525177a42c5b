#version 460
#extension GL_GOOGLE_include_directive : require
// Fur shells' fragments: the strand function (strands.inc) at the shell's height gives the
// coverage (alpha, blended over the shells below), the material module the strand's colour,
// and Kajiya & Kay (1989) its lighting along the strand tangent T (fur.vert.glsl's dP/dh):
//   diffuse   albedo sin(T, L)
//   specular  specular (sin(T, L) sin(T, E) - (T.L)(T.E))^shininess, the cosine of the angle
//             between E and the cone of directions a thin cylinder reflects L into (a mirror
//             cylinder keeps the tangential component: reflected R has R.T = -L.T); E, L point
//             to the eye and the light.
// Self-shadowing, as in the lecture's "加入阴影": ambient occlusion darkening toward the root,
// ao = mix(1 - AO, 1, h); the light reaching height h attenuated by the fur above it along L,
// exp(-SELF_SHADOW (1 - h) / max(N.L, 0.05)) (Beer-Lambert through the layer left above, whose
// path grows as 1 / N.L); no light where N.L <= 0 (the body is in the way); and the frame's
// shadow maps (which hold the fur's shells, alpha-tested).
// Constants: BASE (the base surface: opaque, h = 0), the strand function's, AO, SELF_SHADOW,
// COORDINATES.
// Variants: plain; CASTER=1 (shadow maps: the alpha test only, no colour).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"

layout(constant_id = 0) const bool BASE = false;
layout(constant_id = 1) const int DENSITY = 64;
layout(constant_id = 2) const float THICKNESS = 0.7;
layout(constant_id = 3) const float TAPER = 0.8;
layout(constant_id = 4) const float LENGTH_VARIATION = 0.3;
layout(constant_id = 5) const float AO = 0.6;
layout(constant_id = 7) const float SELF_SHADOW = 0.0;
#include "strands.inc"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec3 worldNormal;
layout(location = 5) in vec3 strandTangent;
layout(location = 6) flat in float height;

// COORDINATES 0: the mesh's uv; 1: the base point's object position projected along the major
// axis of its object normal (a box projection, for meshes without uv; fur_density cells per
// object unit). Both are the base surface's, the same on every shell, so strands stand
// straight through the shells.
layout(constant_id = 9) const int COORDINATES = 0;
vec2 furCoordinates() {
    if (COORDINATES == 0) return uv;
    vec3 a = abs(objectNormal);
    if (a.x >= a.y && a.x >= a.z) return objectPosition.yz;
    if (a.y >= a.z) return objectPosition.xz;
    return objectPosition.xy;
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

vec3 kajiyaKay(vec3 albedo, vec3 position, vec3 t, vec3 n, float h) {
    vec3 e = normalize(frame.cameraPosition.xyz - position);
    float ao = mix(1.0 - AO, 1.0, h);
    vec3 result = draw.shading.x * albedo * ao;
    for (int i = 0; i < frame.lightCount.x; ++i) {
        float visibility = shadowVisibility(i, position); // uniform control flow: derivatives
        vec3 l;
        vec3 radiance = frame.lightColor[i].rgb;
        if (frame.lightVector[i].w == 0.0) {
            l = normalize(-frame.lightVector[i].xyz);
        } else {
            vec3 d = frame.lightVector[i].xyz - position;
            l = normalize(d);
            radiance /= max(dot(d, d), 1e-4);
        }
        float nl = dot(n, l);
        if (nl <= 0.0) continue;
        float transmittance = exp(-SELF_SHADOW * (1.0 - h) / max(nl, 0.05));
        float tl = dot(t, l), te = dot(t, e);
        float sinL = sqrt(max(1.0 - tl * tl, 0.0)), sinE = sqrt(max(1.0 - te * te, 0.0));
        float spec = draw.shading.y * pow(max(sinL * sinE - tl * te, 0.0), draw.shading.z);
        result += radiance * visibility * transmittance * (albedo * ao * sinL + vec3(spec));
    }
    return result;
}

void main() {
    vec2 c = furCoordinates() * float(DENSITY);
    // The pixel's size in cell widths, from the continuous cell coordinate (its derivatives
    // jump nowhere, unlike the distance to the strand's centre's at cell edges).
    float footprint = max(length(dFdx(c)), length(dFdy(c)));
    float alpha = BASE ? 1.0 : strandCoverage(c, height, footprint, false);
    vec3 n = normalize(worldNormal);
    if (BASE && !gl_FrontFacing) n = -n;
    // The base surface has no strand direction: its normal stands in for the roots.
    vec3 t = BASE ? n : normalize(strandTangent);
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 albedo = materialAlbedo(p) * draw.color.rgb;
    vec3 color = kajiyaKay(albedo, worldPosition, t, n, BASE ? 0.0 : height);
    if (alpha <= 0.0) discard; // after every derivative
    outColor = vec4(color, alpha);
}

#endif
