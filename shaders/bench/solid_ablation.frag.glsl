#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-solid's BM_QuadFrames, BENCHMARKS.md "the peer's texture3d
// shape"): the forward pass's fragment shader (shaders/forward/mesh.frag.glsl: same inputs,
// bindings and constants) with its lighting replaced, so one run says what the lighting costs
// around the baked volume's fetch. The bench substitutes a variant for the built-in shader while
// it creates a renderer's pipelines (engine/render/shader_substitute.h).
// Macros (one variant each, shaders/CMakeLists.txt):
//   CONSTANT       a constant colour: the frame without the surface shader's work
//   UNLIT          the material module's base colour (the volume's fetch), unlit
//   PEER_LIGHTING  the peer's texture3d.frag lighting: Lambert plus a lobe (R.V)^16 scaled by
//                  the texture's red, no ambient, one light (texel's directional one)
//   PEER_SHADER    the peer's whole texture3d.frag: its fetch (texture() of the volume at
//                  (uv, depth), depth a uniform: no mapping, no clamp, no size query, red only)
//                  and PEER_LIGHTING's lighting. With the peer's volume (R8, level 0 only) and
//                  camera (turned 15 degrees) it is the peer's frame's shader in texel's frame.
//   OLD_FETCH      production with the volume's fetch as it was before perf7: the coordinate
//                  clamped to level 0's outer texel centres (a size query, six comparisons) and
//                  divided by the extent per component (production now: CLAMP_TO_EDGE, one
//                  reciprocal)
#define TEXEL_DRAW_TECHNIQUE_VEC4 // as the forward shader: draw.technique (unused here)
#include "lighting.glsl"
#include "surface_material.glsl"

#include "mesh_varyings.glsl"

layout(location = 0) out vec4 outColor;

#ifdef OLD_FETCH
vec3 ablatedBakedSolid(vec3 p) {
    vec3 size = vec3(textureSize(solidTexture, 0));
    vec3 s = clamp(p / mapping.solidNoise.w * 0.5 + 0.5, 0.5 / size, 1.0 - 0.5 / size);
    vec4 t = texture(solidTexture, s);
    if ((MATERIAL_SOLID & TEXEL_SOLID_GREY) != 0) return vec3(t.r);
    return t.rgb;
}
#endif

void main() {
#ifdef PEER_SHADER
    // texture3d.frag, with texel's world-space vectors (as PEER_LIGHTING).
    float depth = draw.shading.w + 0.5; // the peer's ubo.depth: not known to the compiler
    vec4 color = texture(solidTexture, vec3(uv, depth));
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(-frame.lightVector[0].xyz);
    vec3 V = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 R = reflect(-L, N);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(R, V), 0.0), 16.0) * color.r;
    outColor = frameOutput(vec3(diffuse * color.r + specular));
#else
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
#if defined(CONSTANT)
    outColor = frameOutput(vec3(0.5, 0.4, 0.3));
#else
#ifdef OLD_FETCH
    vec3 albedo = ablatedBakedSolid(p.objectPosition) * draw.color.rgb;
#else
    vec3 albedo = materialAlbedo(p) * draw.color.rgb;
#endif
#if defined(UNLIT)
    outColor = frameOutput(albedo);
#elif defined(OLD_FETCH)
    // mesh.frag's lighting and emission, as production.
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    outColor = frameOutput(blinnPhong(albedo, worldPosition, n) + draw.technique.rgb);
#else
    vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
    vec3 l = normalize(-frame.lightVector[0].xyz);
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 r = reflect(-l, n);
    float specular = pow(max(dot(r, v), 0.0), 16.0) * albedo.r;
    outColor = frameOutput(max(dot(n, l), 0.0) * albedo + vec3(specular));
#endif
#endif
#endif // PEER_SHADER
}
