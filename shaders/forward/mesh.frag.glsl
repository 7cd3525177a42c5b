#version 460
#extension GL_GOOGLE_include_directive : require
#include "function_textures.glsl"
#include "lighting.glsl"
#include "mapping.glsl"
#include "material.glsl"

layout(set = 0, binding = 1) uniform sampler2D baseTexture; // sRGB formats decode to linear

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 objectPosition;
layout(location = 4) in vec3 objectNormal;

layout(location = 0) out vec4 outColor; // linear HDR radiance

// The material's texture (image or function) at a mapped coordinate, tiled by uv_scale.
// `implicitLod`: sample images with implicit derivatives (UV mapping, and the naive seam mode,
// whose point is to show what implicit derivatives do at the atan2 jump).
vec3 albedoAt(MappedUV m, bool implicitLod) {
    vec2 scale = draw.uvTransform.xy;
    vec2 uv = m.uv * scale, dx = m.dx * scale, dy = m.dy * scale;
    int fn = mapping.mode.w;
    if (fn != TEXEL_FN_IMAGE) return functionTexture(fn, uv, dx, dy);
    return implicitLod ? texture(baseTexture, uv).rgb : textureGrad(baseTexture, uv, dx, dy).rgb;
}

vec3 mappedAlbedo() {
    int mode = mapping.mode.x;
    bool lecture = mapping.mode.y == TEXEL_INVERSE_LECTURE;
    int seam = mapping.mode.z;
    bool naive = seam == TEXEL_SEAM_NAIVE;
    vec3 q = toProjectionFrame(objectPosition);
    if (mode == TEXEL_MAP_UV) return albedoAt(implicitGradients(uv), true);
    if (mode == TEXEL_MAP_PLANAR) return albedoAt(mapPlanar(q), naive);
    if (mode == TEXEL_MAP_CYLINDRICAL)
        return lecture ? albedoAt(mapCylindricalLecture(q), naive) : albedoAt(mapCylindricalExact(q, seam), naive);
    if (mode == TEXEL_MAP_SPHERICAL)
        return lecture ? albedoAt(mapSphericalLecture(q), naive) : albedoAt(mapSphericalExact(q, seam), naive);
    if (mode == TEXEL_MAP_CUBE) return albedoAt(mapCube(q, seam), naive);
    // Triplanar: the normal's side picks each projection's orientation (mapTriplanarAxis).
    vec3 nq = toProjectionFrameDirection(objectNormal);
    nq = gl_FrontFacing ? nq : -nq;
    vec3 w = triplanarWeights(nq, mapping.params.x);
    vec3 c = vec3(0.0);
    for (int i = 0; i < 3; ++i)
        c += w[i] * albedoAt(mapTriplanarAxis(q, nq, i), naive);
    return c;
}

void main() {
    vec3 albedo = mappedAlbedo() * draw.color.rgb;
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    outColor = vec4(blinnPhong(albedo, worldPosition, n), 1.0);
}
