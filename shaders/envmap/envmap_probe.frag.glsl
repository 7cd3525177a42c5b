#version 460
#extension GL_GOOGLE_include_directive : require
// Technique "envmap" reflecting a cube probe (passes/envmap/envmap_probe.h): the dynamic cube
// map rendered this frame from the mesh's centre (DYNAMIC), and/or the cube looked up by box
// projection (BOX, parallax correction). The Fresnel weight and the mix over the lit base are
// env_reflection.inc's (its constants 10-13, the lookup always the cube), as in envmap.frag.glsl:
// R = reflect(-V, N); Out = mix(lit base colour, radiance, env_mix * F).
// Specialization constants of its own:
//   DYNAMIC (1) the cube at binding 7 (and 10) is the dynamic one: world directions as they are
//           (no environment rotation), radiance as the views drew it (no intensity).
//   BOX     (2) follow R from the point to where it leaves the box and look up the direction
//           from the cube's capture centre to that exit point (Bjorke 2004; Lagarde 2012).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "lighting.glsl"
#include "surface_material.glsl"
#include "env_reflection.inc"

layout(constant_id = 1) const bool DYNAMIC = false;
layout(constant_id = 2) const bool BOX = false;

layout(set = 0, binding = 11, std140) uniform Probe {
    vec4 boxMin, boxMax; // world space
    vec4 centre;         // xyz the capture centre; w the dynamic prefiltered cube's last level
} probe;

#include "mesh_varyings.glsl"

layout(location = 0) out vec4 outColor;

// The lookup direction of the ray p + t r: r itself, or (BOX) from the capture centre to the
// ray's exit from the box (p inside it: the farther slab of each axis, the nearest of those).
vec3 lookupDirection(vec3 p, vec3 r) {
    if (!BOX) return r;
    vec3 far = mix(probe.boxMin.xyz, probe.boxMax.xyz, step(0.0, r));
    vec3 t = (far - p) / r; // +inf on an axis r does not move along
    float exit = max(min(min(t.x, t.y), t.z), 0.0);
    return p + exit * r - probe.centre.xyz;
}

vec3 probeRadiance(vec3 d, float roughness) {
    if (!DYNAMIC) return environmentAlong(d, roughness);
    vec3 c = envCubeVector(d);
    vec3 radiance = ENV_ROUGH ? textureLod(envPrefiltered, c, roughness * probe.centre.w).rgb
                              : texture(envCube, c).rgb;
    // A display-format cube holds clamp(radiance * exposure) (frame.glsl's frameOutput).
    if (TEXEL_DISPLAY) radiance /= frame.display.x;
    return radiance;
}

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    // draw.technique: x f0, y env_mix, z roughness (passes/envmap/envmap_probe.cpp)
    EnvReflection m = EnvReflection(draw.technique.x, draw.technique.y, draw.technique.z);
    vec3 radiance = probeRadiance(lookupDirection(worldPosition, reflect(-v, n)), m.roughness);
    outColor = frameOutput(mixEnvironment(p, n, v, m, radiance));
}
