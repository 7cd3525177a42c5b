#version 460
#extension GL_GOOGLE_include_directive : require
// Environment mapping (Blinn and Newell 1976, the lecture's 环境映射): the view ray reflected at
// the surface point, R = reflect(-V, N), looks the distant environment up in the direction R
// (the environment is infinitely far: the point's position does not matter, only R).
// Specialization constants (one pipeline per combination used):
//   LOOKUP  0 the cube (trilinear, seamless), 1 the lat-long map (textureGrad with u's derivative
//           wrapped across the seam), 2 the sphere map (Miller and Hoffman's mirror ball, made
//           from the cube; its resolution falls towards the rim, which looks up -Z).
//   ROUGH   roughness > 0 (cube only): the cube prefiltered over a GGX lobe per level
//           (prefilter_ggx.comp.glsl), read at level roughness * last level.
//   FRESNEL 0 none (the reflection's weight is 1), 1 Schlick's approximation
//           F = f0 + (1 - f0) (1 - N.V)^5.
// Out = mix(lit base colour, environment radiance, env_mix * F): with fresnel none and
// env_mix 1, the environment alone, unmodulated.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "lighting.glsl"
#include "surface_material.glsl"

layout(constant_id = 0) const int LOOKUP = 0;
layout(constant_id = 1) const int FRESNEL = 0;
layout(constant_id = 2) const bool ROUGH = false;
// fresnel none and env_mix 1: the output is the environment alone, so the lit base colour (a
// texture lookup and the lights' loop) is not computed at all.
layout(constant_id = 3) const bool PURE = false;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 objectPosition;
layout(location = 4) in vec3 objectNormal;

layout(location = 0) out vec4 outColor; // linear HDR radiance

vec3 environmentAlong(vec3 r) {
    if (ROUGH) return envPrefilteredRadiance(r, draw.technique.z);
    if (LOOKUP == 0) return envCubeRadiance(r);
    vec3 e = envRotate(r, env.rotation.xy);
    if (LOOKUP == 1) {
        vec2 t = envLatLongUV(e);
        vec2 dx = dFdx(t), dy = dFdy(t);
        dx.x -= round(dx.x); // across the seam u jumps by 1: the footprint does not
        dy.x -= round(dy.x);
        // A row of the map at polar angle pi v is a circle of radius sin(pi v): its texels are
        // that much narrower than they are wide, so the footprint's u extent in texels grows as
        // 1 / sin towards the poles although its solid angle does not. Scaling it back keeps the
        // level of detail the one the footprint's angular size asks for (else the polar caps
        // blur over their whole ring); the rows there hold the same direction many times over.
        float s = max(sin(ENV_PI * t.y), 1.0 / 1024.0);
        dx.x *= s;
        dy.x *= s;
        return env.params.x * textureGrad(envLatLong, t, dx, dy).rgb;
    }
    return env.params.x * texture(envSphereMap, envSphereMapUV(e)).rgb;
}

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 r = reflect(-v, n);
    vec3 radiance = environmentAlong(r);
    if (PURE) {
        outColor = vec4(radiance, 1.0);
        return;
    }
    vec3 lit = blinnPhong(materialAlbedo(p) * draw.color.rgb, worldPosition, n);
    float f = 1.0;
    if (FRESNEL == 1) {
        float f0 = draw.technique.x;
        f = f0 + (1.0 - f0) * pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 5.0);
    }
    outColor = vec4(mix(lit, radiance, draw.technique.y * f), 1.0);
}
