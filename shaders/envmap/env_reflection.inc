// The reflection of the scene's environment at a surface point, shared by technique "envmap"
// (shaders/envmap/envmap.frag.glsl: the interpolated normal; envmap_probe.frag.glsl: a dynamic
// or box-projected cube, through mixEnvironment) and "embm" (shaders/envmap/embm.frag.glsl:
// bump's perturbed normal N~). The view ray reflected at the
// point, R = reflect(-V, N), looks the distant environment up in the direction R (the
// environment is infinitely far: the point's position does not matter, only R).
// Specialization constants (one pipeline per combination used; C++: passes/envmap/
// env_reflection.h):
//   ENV_LOOKUP  (10) 0 the cube (trilinear, seamless), 1 the lat-long map (textureGrad with u's
//               derivative wrapped across the seam), 2 the sphere map (Miller and Hoffman's
//               mirror ball, made from the cube; its resolution falls towards the rim, -Z).
//   ENV_FRESNEL (11) 0 none (the reflection's weight is 1), 1 Schlick's approximation
//               F = f0 + (1 - f0) (1 - N.V)^5.
//   ENV_ROUGH   (12) roughness > 0 (cube only): the cube prefiltered over a GGX lobe per level
//               (prefilter_ggx.comp.glsl), read at level roughness * last level.
//   ENV_PURE    (13) fresnel none and env_mix 1: the output is the environment alone, so the lit
//               base colour (a texture lookup and the lights' loop) is not computed at all.
// Out = mix(lit base colour, environment radiance, env_mix * F): with fresnel none and
// env_mix 1, the environment alone, unmodulated.
// The includer defines TEXEL_ENVIRONMENT_BINDINGS and includes environment.glsl, lighting.glsl
// and surface_material.glsl first.
#ifndef TEXEL_ENV_REFLECTION_INC
#define TEXEL_ENV_REFLECTION_INC

layout(constant_id = 10) const int ENV_LOOKUP = 0;
layout(constant_id = 11) const int ENV_FRESNEL = 0;
layout(constant_id = 12) const bool ENV_ROUGH = false;
layout(constant_id = 13) const bool ENV_PURE = false;

// The material's reflection parameters (each technique's push constants).
struct EnvReflection {
    float f0, envMix, roughness;
};

// Radiance from the environment along world direction r. Call in uniform control flow (the
// lat-long lookup's screen-space derivatives).
vec3 environmentAlong(vec3 r, float roughness) {
    if (ENV_ROUGH) return envPrefilteredRadiance(r, roughness);
    if (ENV_LOOKUP == 0) return envCubeRadiance(r);
    vec3 e = envRotate(r, env.rotation.xy);
    if (ENV_LOOKUP == 1) {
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

// The surface's radiance given the reflected `radiance` it sees: unit normal n (towards the
// viewer's side) and unit direction to the viewer v at point p, the reflection weighted by
// `m`'s Fresnel and env_mix over the lit base colour. Shared with the cube probes
// (envmap_probe.frag.glsl), which find the radiance their own way.
vec3 mixEnvironment(SurfacePoint p, vec3 n, vec3 v, EnvReflection m, vec3 radiance) {
    if (ENV_PURE) return radiance;
    vec3 lit = blinnPhongUnit(materialAlbedo(p) * materialTint(), p.worldPosition, n, v);
    float f = 1.0;
    if (ENV_FRESNEL == 1) {
        // (1 - N.V)^5 by multiplications: llvmpipe makes pow() an exp2 of a log2, two
        // polynomials a pixel.
        float c = 1.0 - clamp(dot(n, v), 0.0, 1.0), c2 = c * c;
        f = m.f0 + (1.0 - m.f0) * (c2 * c2 * c);
    }
    return mix(lit, radiance, m.envMix * f);
}

// The surface reflecting the distant environment along R = reflect(-V, N).
vec3 reflectEnvironment(SurfacePoint p, vec3 n, vec3 v, EnvReflection m) {
    return mixEnvironment(p, n, v, m, environmentAlong(reflect(-v, n), m.roughness));
}

#endif
