#version 460
#extension GL_GOOGLE_include_directive : require
// Bump mapping (Blinn 1978): lighting with the lecture's perturbed normal N~
// (shaders/common/bump_normal.glsl, shared with technique "embm"; its specialization constants
// SURFACE 0 and HEIGHT 1, bindings 6 and 7).
// The base colour is the material module's (surface_material.glsl: any mapping and filter, its
// constants 40-47, bindings 1-5). Specialization constants (one pipeline per combination used):
//   VIEW    0 lit (Blinn-Phong with shadows), 1 the world normal as a colour, n * 0.5 + 0.5.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "lighting.glsl"
#include "surface_material.glsl"
#include "bump_normal.glsl"

layout(constant_id = 3) const int VIEW = 0;

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    vec3 n = bumpWorldNormal();
    if (VIEW == 1) {
        outColor = frameOutput(n * 0.5 + 0.5);
    } else {
        SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                      worldPosition, gl_FrontFacing);
        outColor = frameOutput(blinnPhong(materialAlbedo(p) * materialTint(), worldPosition, n));
    }
}
