#version 460
#extension GL_GOOGLE_include_directive : require
// Environment map + bump map (the lecture's "Environment map + bump map" figures; Blinn 1978's
// perturbed normal): the view ray reflected off bump's N~ (shaders/common/bump_normal.glsl, the
// same code technique "bump" lights with: its constants SURFACE 0, HEIGHT 1, bindings 6 and 7)
// looks up the environment as technique "envmap" does (env_reflection.inc: constants 10-13),
// whose bindings move to 8-12 (TEXEL_ENVIRONMENT_BINDING).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#define TEXEL_ENVIRONMENT_BINDINGS
#define TEXEL_ENVIRONMENT_BINDING 8
#include "environment.glsl"
#include "lighting.glsl"
#include "surface_material.glsl"
#include "bump_normal.glsl"
#include "env_reflection.inc"

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 n = bumpWorldNormal();
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    // draw.technique: x height_scale, y f0, z env_mix, w roughness
    // (passes/envmap/embm_technique.h)
    EnvReflection m = EnvReflection(draw.technique.y, draw.technique.z, draw.technique.w);
    outColor = frameOutput(reflectEnvironment(p, n, v, m));
}
