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
//   PEER_AT_Y      with PEER_SHADER: the volume fetched at (u, depth, v), a y slice, as
//                  production's quad reads it (the plane's object y is constant): the same
//                  texels' count, production's memory order
//   PEER_AT_OBJECT with PEER_SHADER: the volume fetched where production fetches it, the
//                  object position through the box's scale per fragment
//   AT_Z_SLICE     production with its volume fetched at s.xzy: the quad reads a z slice (the
//                  peer's memory order; another picture, the same work)
//   REPLICA        production's shading written out; with it NO_FRONT (no back-face flip),
//                  NO_AMBIENT, NO_EMISSION, NO_TINT (no draw.color), NO_LIGHT_COLOR,
//                  NO_SPECULAR_SCALE and SCALAR_GREY (the grey carried as one float) each
//                  remove one piece (not the picture: what each piece costs); GREY_DRAW reads
//                  the draw's colour and emission as grey (.rrr), GREY_LIGHT the light's:
//                  with both every channel's arithmetic is the same, which the compiler can
//                  do once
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
#if defined(PEER_AT_Y)
    vec4 color = texture(solidTexture, vec3(uv.x, depth, uv.y));
#elif defined(PEER_AT_OBJECT)
    vec4 color = texture(solidTexture, objectPosition * (0.5 / mapping.solidNoise.w) + 0.5);
#else
    vec4 color = texture(solidTexture, vec3(uv, depth));
#endif
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(-frame.lightVector[0].xyz);
    vec3 V = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 R = reflect(-L, N);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(R, V), 0.0), 16.0) * color.r;
    outColor = frameOutput(vec3(diffuse * color.r + specular));
#elif defined(REPLICA)
    // Production's shading for this draw written out (mesh.frag, materialBakedSolid for a grey
    // volume, blinnPhongUnit for one directional light without shadows), each NO_* macro
    // removing one piece of it (not the picture: where the two rows' ~9 % is).
    vec3 s = objectPosition * (0.5 / mapping.solidNoise.w) + 0.5;
#ifdef SCALAR_GREY
    float albedo = texture(solidTexture, s).r;
#ifndef NO_TINT
    albedo *= draw.color.r;
#endif
#else
    vec3 albedo = vec3(texture(solidTexture, s).r);
#if defined(GREY_DRAW)
    albedo *= draw.color.rrr;
#elif !defined(NO_TINT)
    albedo *= draw.color.rgb;
#endif
#endif
#ifdef NO_FRONT
    vec3 n = normalize(worldNormal);
#else
    vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
#endif
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 l = -frame.lightVector[0].xyz;
    vec3 result = vec3(0.0);
#ifndef NO_AMBIENT
    result += draw.shading.x * albedo;
#endif
    float nl = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float spec = specularPower(max(dot(n, h), 0.0));
#ifndef NO_SPECULAR_SCALE
    spec *= draw.shading.y;
#endif
    spec = nl > 0.0 ? spec : 0.0;
#ifdef NO_LIGHT_COLOR
    result += albedo * nl + vec3(spec);
#elif defined(GREY_LIGHT)
    result += frame.lightColor[0].rrr * (albedo * nl + vec3(spec));
#else
    result += frame.lightColor[0].rgb * (albedo * nl + vec3(spec));
#endif
#if defined(GREY_DRAW)
    result += draw.technique.rrr;
#elif !defined(NO_EMISSION)
    result += draw.technique.rgb;
#endif
    outColor = frameOutput(result);
#else
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
#if defined(CONSTANT)
    outColor = frameOutput(vec3(0.5, 0.4, 0.3));
#else
#if defined(OLD_FETCH)
    vec3 albedo = ablatedBakedSolid(p.objectPosition) * draw.color.rgb;
#elif defined(AT_Z_SLICE)
    vec3 albedo =
        vec3(texture(solidTexture, (p.objectPosition * (0.5 / mapping.solidNoise.w) + 0.5).xzy).r) *
        draw.color.rgb;
#else
    vec3 albedo = materialAlbedo(p) * draw.color.rgb;
#endif
#if defined(UNLIT)
    outColor = frameOutput(albedo);
#elif defined(OLD_FETCH) || defined(AT_Z_SLICE)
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
