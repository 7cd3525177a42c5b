#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's fragment shader: the material module's base colour (surface_material.glsl:
// mapping, inverse, seam, function texture and filter, each a specialization constant, so each
// pipeline -- ForwardPass keeps one per combination its draws use -- holds only its own path:
// lavapipe folds the constants when it compiles the pipeline, and pays for every branch left in
// a shader, taken or not), lit by Blinn-Phong. Its UBER mode (texel-bench-frame) is the
// module's.
#include "lighting.glsl"
#include "surface_material.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 objectPosition;
layout(location = 4) in vec3 objectNormal;

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    vec3 albedo = materialAlbedo(p) * draw.color.rgb;
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    outColor = frameOutput(blinnPhong(albedo, worldPosition, n));
}
