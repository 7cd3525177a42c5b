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
#define TEXEL_DRAW_TECHNIQUE_VEC4 // as the forward shader: draw.technique (unused here)
#include "lighting.glsl"
#include "surface_material.glsl"

#include "mesh_varyings.glsl"

layout(location = 0) out vec4 outColor;

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
#if defined(CONSTANT)
    outColor = frameOutput(vec3(0.5, 0.4, 0.3));
#else
    vec3 albedo = materialAlbedo(p) * draw.color.rgb;
#if defined(UNLIT)
    outColor = frameOutput(albedo);
#else
    vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
    vec3 l = normalize(-frame.lightVector[0].xyz);
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 r = reflect(-l, n);
    float specular = pow(max(dot(r, v), 0.0), 16.0) * albedo.r;
    outColor = frameOutput(max(dot(n, l), 0.0) * albedo + vec3(specular));
#endif
#endif
}
