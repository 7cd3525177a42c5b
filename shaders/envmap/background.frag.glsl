#version 460
#extension GL_GOOGLE_include_directive : require
// The environment seen through each pixel: the view ray from the camera through the pixel's
// near-plane point (invViewProj), looked up in the cube. The near plane, not the far one: a
// mirror's view has an oblique projection (Lengyel) whose far plane is tilted, and for some
// pixels its point lies behind the eye, which turns the ray around; the near plane is the
// mirror itself, in front of the reflected eye wherever the mirror shows the view
// (tests/conformance/mirror_test.cpp: the far plane's point gave RMSE 0.44 in the mirror).
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(location = 0) in vec2 ndc;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 near = frame.invViewProj * vec4(ndc, 0.0, 1.0);
    vec3 dir = near.xyz / near.w - frame.cameraPosition.xyz;
    outColor = vec4(envCubeRadiance(dir), 1.0);
}
