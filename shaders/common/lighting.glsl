// Blinn-Phong lighting (Blinn 1977): diffuse N.L plus specular (N.H)^shininess per light,
// point lights fall off with the inverse square of distance.
#ifndef TEXEL_LIGHTING_GLSL
#define TEXEL_LIGHTING_GLSL
#include "frame.glsl"

vec3 blinnPhong(vec3 albedo, vec3 position, vec3 normal) {
    vec3 n = normalize(normal);
    vec3 v = normalize(frame.cameraPosition.xyz - position);
    vec3 result = draw.shading.x * albedo;
    for (int i = 0; i < frame.lightCount.x; ++i) {
        vec3 l;
        vec3 radiance = frame.lightColor[i].rgb;
        if (frame.lightVector[i].w == 0.0) {
            l = normalize(-frame.lightVector[i].xyz);
        } else {
            vec3 d = frame.lightVector[i].xyz - position;
            l = normalize(d);
            radiance /= max(dot(d, d), 1e-4);
        }
        float nl = max(dot(n, l), 0.0);
        if (nl <= 0.0) continue;
        vec3 h = normalize(l + v);
        float spec = draw.shading.y * pow(max(dot(n, h), 0.0), draw.shading.z);
        result += radiance * (albedo * nl + vec3(spec));
    }
    return result;
}

#endif
