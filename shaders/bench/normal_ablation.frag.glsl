#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-peer's normal-mapping ablation, BENCHMARKS.md "Against the
// peer"): the normal technique's fragment shader (shaders/normal/normal.frag.glsl) with one
// part at a time replaced, so one run says what each part of the full-screen normal-mapped
// frame costs. The bench substitutes a variant for the built-in shader while it creates a
// renderer's pipelines (engine/render/shader_substitute.h); the layout (bindings 1-6, push
// constants, inputs) is the technique's, so nothing else changes. With no macro this is the
// technique's shader for the built-in plane (SURFACE plane, VIEW lit, GREEN of the file) as it
// was before issue 24's change (object-space normal, then worldNormal's cofactor product and
// normalize; blinnPhong normalizes again), so one run also compares the two.
// Macros (one variant each, shaders/CMakeLists.txt):
//   CONSTANT       writes a constant colour: the frame without the surface shader's work
//   BASE_ONLY      the material module's base colour, unlit (one sRGB trilinear read)
//   NORMAL_ONLY    the normal map's value, unlit (one UNORM trilinear read)
//   BASE_UNORM     the base colour read from the normal map's (8-bit UNORM) image instead of
//                  the sRGB base texture, at an offset (other texels, the same footprint):
//                  what the sRGB decode costs (llvmpipe filters 8-bit UNORM in fixed point,
//                  sRGB in float after decoding each texel)
//   NORMAL_LOD0    the normal map read at level 0 (the peer's textureLod 0)
//   NO_LIGHTING    albedo times a term of n instead of blinnPhong (the light loop's cost)
//   PEER_LIGHTING  the peer's lighting (one directional light, ambient 0.2, specular 0.15
//                  (N.H)^32) in place of blinnPhong
//   NO_FRAME       the object-space normal as the shading normal: no tangent normalization,
//                  mirror signs or cofactor (the tangent frame's per-pixel cost)
//   PEER           all of the peer's choices at once: level-0 normal read, its lighting, no frame
#include "../normal/normal_interface.inc"

#ifdef PEER
#define NORMAL_LOD0
#define PEER_LIGHTING
#define NO_FRAME
#endif

#include "peer_lighting.inc"

void main() {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);
    SurfacePoint p = SurfacePoint(uv, duvdx, duvdy, objectPosition, objectNormal, worldPosition,
                                  gl_FrontFacing);
#if defined(CONSTANT)
    outColor = frameOutput(vec3(0.5, 0.4, 0.3));
#elif defined(BASE_ONLY)
    outColor = frameOutput(materialAlbedo(p) * draw.color.rgb);
#elif defined(NORMAL_ONLY)
    outColor = frameOutput(texture(normalMap, t * uv).rgb);
#else
    SurfaceFrame f = analyticFrame(SURFACE == TEXEL_SURFACE_MESH ? TEXEL_SURFACE_PLANE : SURFACE, uv);
#ifdef NORMAL_LOD0
    vec3 m = normalize(textureLod(normalMap, t * uv, 0.0).rgb * 2.0 - 1.0);
#else
    vec3 m = normalize(texture(normalMap, t * uv).rgb * 2.0 - 1.0);
#endif
    float alongV = GREEN == 0 ? -m.g : m.g;
#ifdef NO_FRAME
    vec3 n = vec3(m.r, m.b, alongV);
#else
    vec2 mirror = vec2(t[0][0] < 0.0 ? -1.0 : 1.0, t[1][1] < 0.0 ? -1.0 : 1.0);
    vec3 tu = dot(f.pu, f.pu) > 0.0 ? normalize(f.pu) : vec3(0.0);
    vec3 tv = dot(f.pv, f.pv) > 0.0 ? normalize(f.pv) : vec3(0.0);
    vec3 objectN = mirror.x * m.r * tu + mirror.y * alongV * tv + m.b * f.n;
    vec3 n = worldNormal(draw.model, objectN);
#endif
    if (!gl_FrontFacing) n = -n;
#ifdef BASE_UNORM
    vec3 albedo = texture(normalMap, t * uv + vec2(0.5)).rgb * draw.color.rgb;
#else
    vec3 albedo = materialAlbedo(p) * draw.color.rgb;
#endif
#if defined(NO_LIGHTING)
    outColor = frameOutput(albedo * (0.5 + 0.5 * n.y));
#elif defined(PEER_LIGHTING)
    outColor = frameOutput(peerLighting(albedo, n));
#else
    outColor = frameOutput(blinnPhong(albedo, worldPosition, n));
#endif
#endif
}
