#version 460
#extension GL_GOOGLE_include_directive : require
// The environment seen through each pixel: the view ray from the camera through the pixel's
// near-plane point (interpolated by background.vert.glsl), looked up in the cube, written as the
// frame's output (frameOutput: HDR radiance, or with direct display what the tonemap pass would
// make of it). The near plane, not the far one: a mirror's view has an oblique projection
// (Lengyel) whose far plane is tilted, and for some pixels its point lies behind the eye, which
// turns the ray around; the near plane is the mirror itself, in front of the reflected eye
// wherever the mirror shows the view (tests/conformance/mirror_test.cpp: the far plane's point
// gave RMSE 0.44 in the mirror).
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(location = 0) noperspective in vec4 ray; // (near.xyz - eye near.w, near.w)
layout(location = 0) out vec4 outColor;

void main() {
    outColor = frameOutput(envCubeRadiance(ray.xyz / ray.w));
}
