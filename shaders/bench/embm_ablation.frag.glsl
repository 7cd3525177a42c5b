#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-envmap's BM_EmbmAblation): shaders/envmap/embm.frag.glsl over
// the lit base (Schlick) with one part replaced at a time, substituted for it while a renderer
// makes its pipelines (tools/bench/shader_ablation.h). Macros (none: the production work):
//   SMOOTH_N   the interpolated normal instead of bump's N~ (for the lighting and the reflection)
//   TAP_CONST  the reflection's cube tap replaced by a constant radiance
//   TAP_DIR    the cube tap replaced by the tap's vector as a colour (0.5 + 0.5 c: the reflection
//              still computed, no tap)
//   TAP_GRAD   the cube tap by textureGrad with the derivatives of the unperturbed reflection
//              (the smooth surface's footprint: the level a mirror of the same shape reads)
//   TAP_LOD0   the cube tap at textureLod(..., 0)
//   TAP_LOD4   the cube tap at textureLod(..., 4) (32^2 faces of the bench's 512^2: every
//              fetch in cache, one level)
//   TAP_BIAS2  the cube tap with the implicit level biased by +2 (coarser, still trilinear)
//   NO_LIGHTS  the lit base colour is the albedo alone (no lights' loop)
//   NO_FRESNEL the reflection's weight is env_mix (no Schlick term)
//   NO_TRIG    every sin and cos replaced by a linear stand-in (the analytic frames' and the sine
//              height's trigonometry: not the picture)
//   NO_COFACTOR N~ to world by the model matrix's 3x3 itself (exact for the bench's uniform
//              scales up to length, which the normalize removes): the cofactor's cost
//   MIRROR     the output is the reflection's radiance alone (no lit base: the tap's share of
//              the frame is larger, so its differences stand out of the noise)
//   ONE_FACE   the tap's vector squeezed onto the +X face, (1, 0.7 c.y, 0.7 c.z) (not the
//              picture): the face coordinate varies 0.4-0.7 times as fast as the unit vector's
//              (a level 0.5-1.3 finer, which if anything costs more), but every lane reads one
//              face and no footprint reaches an edge: what face changes within a vector and the
//              seamless edge path cost
#ifdef NO_TRIG
#define sin(x) (0.3 * (x))
#define cos(x) (1.0 - 0.2 * (x))
#endif
#define TEXEL_DRAW_TECHNIQUE_VEC4
#define TEXEL_ENVIRONMENT_BINDINGS
#define TEXEL_ENVIRONMENT_BINDING 8
#include "environment.glsl"
#include "lighting.glsl"
#include "surface_material.glsl"
#ifdef NO_COFACTOR
#include "parametric_surfaces.glsl"
#define worldNormal(model, n) normalize(mat3(model) * (n))
#endif
#include "bump_normal.glsl"

layout(location = 0) out vec4 outColor;

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 n0 = normalize(worldNormal(draw.model, objectNormal));
    n0 = gl_FrontFacing ? n0 : -n0;
#ifdef SMOOTH_N
    vec3 n = n0;
#else
    vec3 n = bumpWorldNormal();
#endif
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 r = reflect(-v, n);
    vec3 c = envCubeVector(envRotate(r, env.rotation.xy));
#ifdef ONE_FACE
    c = vec3(1.0, 0.7 * c.y, 0.7 * c.z);
#endif
#if defined(TAP_CONST)
    vec3 radiance = vec3(0.5);
#elif defined(TAP_DIR)
    vec3 radiance = 0.5 + 0.5 * c;
#elif defined(TAP_GRAD)
    vec3 c0 = envCubeVector(envRotate(reflect(-v, n0), env.rotation.xy));
    vec3 radiance = env.params.x * textureGrad(envCube, c, dFdx(c0), dFdy(c0)).rgb;
#elif defined(TAP_LOD0)
    vec3 radiance = env.params.x * textureLod(envCube, c, 0.0).rgb;
#elif defined(TAP_LOD4)
    vec3 radiance = env.params.x * textureLod(envCube, c, 4.0).rgb;
#elif defined(TAP_BIAS2)
    vec3 radiance = env.params.x * texture(envCube, c, 2.0).rgb;
#else
    vec3 radiance = env.params.x * texture(envCube, c).rgb;
#endif
#ifdef NO_LIGHTS
    vec3 lit = materialAlbedo(p) * draw.color.rgb;
#else
    vec3 lit = blinnPhongUnit(materialAlbedo(p) * draw.color.rgb, p.worldPosition, n, v);
#endif
    float f = draw.technique.z;
#ifndef NO_FRESNEL
    float k = 1.0 - clamp(dot(n, v), 0.0, 1.0), k2 = k * k;
    f *= draw.technique.y + (1.0 - draw.technique.y) * (k2 * k2 * k);
#endif
#ifdef MIRROR
    outColor = frameOutput(radiance);
#else
    outColor = frameOutput(mix(lit, radiance, f));
#endif
}
