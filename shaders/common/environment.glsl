// The scene's environment (docs/environment.md): the directions of its lat-long map, cube
// faces and sphere map, shared by the conversions (shaders/envmap/*.comp.glsl), the background
// and every technique that reads it. Must match engine/render/environment_source.h.
#ifndef TEXEL_ENVIRONMENT_GLSL
#define TEXEL_ENVIRONMENT_GLSL

const float ENV_PI = 3.14159265358979;

// Vulkan's cube-face table is laid out for a left-handed frame; flipping z makes each face an
// upright, unmirrored picture in texel's right-handed world (so world -Z is layer 4).
vec3 envCubeVector(vec3 d) {
    return vec3(d.x, d.y, -d.z);
}

// The point of cube layer `layer` at texel position (s, t) in [-1, 1]^2 (s right, t down, as
// stored), on the face's plane |major axis| = 1, as an environment direction: the inverse of the
// Vulkan spec's "Cube Map Face Selection" table, z flipped (envCubeVector is its own inverse).
vec3 envCubeFacePoint(int layer, vec2 st) {
    float a = st.x, b = st.y;
    vec3 r;
    if (layer == 0) r = vec3(1.0, -b, -a);
    else if (layer == 1) r = vec3(-1.0, -b, a);
    else if (layer == 2) r = vec3(a, 1.0, b);
    else if (layer == 3) r = vec3(a, -1.0, -b);
    else if (layer == 4) r = vec3(a, -b, 1.0);
    else r = vec3(-a, -b, -1.0);
    return envCubeVector(r);
}

// The direction through texel (s, t) of cube layer `layer` (envCubeFacePoint), unit length.
vec3 envCubeDirection(int layer, vec2 st) {
    return normalize(envCubeFacePoint(layer, st));
}

// Lat-long: the centre column looks down -Z, u grows towards +X, the top row is +Y.
vec2 envLatLongUV(vec3 d) {
    d = normalize(d);
    return vec2(0.5 + atan(d.x, -d.z) / (2.0 * ENV_PI), acos(clamp(d.y, -1.0, 1.0)) / ENV_PI);
}
vec3 envLatLongDirection(vec2 uv) {
    float phi = 2.0 * ENV_PI * (uv.x - 0.5), theta = ENV_PI * uv.y;
    return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

// Sphere map (Miller and Hoffman's mirror ball): a ball photographed from far along +Z, so its
// centre reflects +Z and its rim -Z. Image row 0 is the ball's top (+Y).
vec2 envSphereMapUV(vec3 r) {
    r = normalize(r);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return vec2(r.x / m + 0.5, 0.5 - r.y / m);
}
// Texels outside the ball take its rim's direction (-Z).
vec3 envSphereMapDirection(vec2 uv) {
    vec2 p = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
    float rr = dot(p, p);
    if (rr >= 1.0) return vec3(0.0, 0.0, -1.0);
    vec3 n = vec3(p, sqrt(1.0 - rr));
    // reflect((0, 0, -1), n)
    return vec3(2.0 * n.z * n.x, 2.0 * n.z * n.y, 2.0 * n.z * n.z - 1.0);
}

// The environment's own direction of world direction d: R_y(-rotation) d, `cs` = (cos, sin) of
// the rotation (the map turns counter-clockwise seen from above).
vec3 envRotate(vec3 d, vec2 cs) {
    return vec3(cs.x * d.x - cs.y * d.z, d.y, cs.y * d.x + cs.x * d.z);
}

// The environment's bindings in a pass that reads it (C++: passes/envmap/environment_map.h,
// kEnvironmentBinding): define TEXEL_ENVIRONMENT_BINDINGS before including this file, and
// TEXEL_ENVIRONMENT_BINDING to move the five bindings' first from 6 (embm: 8, after bump's
// height image and patches).
#ifdef TEXEL_ENVIRONMENT_BINDINGS
#ifndef TEXEL_ENVIRONMENT_BINDING
#define TEXEL_ENVIRONMENT_BINDING 6
#endif
layout(set = 0, binding = TEXEL_ENVIRONMENT_BINDING, std140) uniform EnvironmentUniforms {
    vec4 rotation; // cos, sin of the rotation about +y
    vec4 params;   // x intensity, y the cube's mip count, z the prefiltered cube's last level
} env;
layout(set = 0, binding = TEXEL_ENVIRONMENT_BINDING + 1) uniform samplerCube envCube;
layout(set = 0, binding = TEXEL_ENVIRONMENT_BINDING + 2) uniform sampler2D envLatLong;
layout(set = 0, binding = TEXEL_ENVIRONMENT_BINDING + 3) uniform sampler2D envSphereMap;
// Level k holds the GGX lobe of roughness k / last level (prefilter_ggx.comp.glsl).
layout(set = 0, binding = TEXEL_ENVIRONMENT_BINDING + 4) uniform samplerCube envPrefiltered;

// Radiance arriving from world direction d, by the cube (trilinear, the hardware's seamless
// cube filtering), times the intensity.
vec3 envCubeRadiance(vec3 d) {
    return env.params.x * texture(envCube, envCubeVector(envRotate(d, env.rotation.xy))).rgb;
}

// The environment over the GGX lobe of `roughness` about world direction r: the prefiltered
// cube's levels, interpolated (roughness 0 = level 0 = the cube).
vec3 envPrefilteredRadiance(vec3 r, float roughness) {
    vec3 c = envCubeVector(envRotate(r, env.rotation.xy));
    return env.params.x * textureLod(envPrefiltered, c, roughness * env.params.z).rgb;
}
#endif

#endif
