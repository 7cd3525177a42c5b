#version 460
#extension GL_GOOGLE_include_directive : require
// Environment mapping (Blinn and Newell 1976, the lecture's 环境映射) off the mesh's
// interpolated normal: env_reflection.inc (shared with technique "embm") does the lookup,
// Fresnel weight and mix over the lit base colour; its specialization constants are 10-13.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "lighting.glsl"
#include "surface_material.glsl"
#include "env_reflection.inc"

#include "mesh_varyings.glsl"

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    // draw.technique: x f0, y env_mix, z roughness (passes/envmap/envmap_technique.h)
    EnvReflection m = EnvReflection(draw.technique.x, draw.technique.y, draw.technique.z);
    outColor = frameOutput(reflectEnvironment(p, n, v, m));
}
