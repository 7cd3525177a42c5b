#version 460
#extension GL_GOOGLE_include_directive : require
// The environment seen through each pixel: the view ray from the camera through the pixel's
// far-plane point (invViewProj), looked up in the cube.
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(location = 0) in vec2 ndc;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 far = frame.invViewProj * vec4(ndc, 1.0, 1.0);
    vec3 dir = far.xyz / far.w - frame.cameraPosition.xyz;
    outColor = vec4(envCubeRadiance(dir), 1.0);
}
