#version 460
#extension GL_GOOGLE_include_directive : require
// One triangle covering the viewport at the far plane (z = w: depth 1), and each corner's view
// ray: the camera's near-plane point there (invViewProj) as a homogeneous point `near` less the
// eye, near.xyz - eye * near.w. That is linear in the screen position, so interpolated without
// perspective it is exact at every pixel, and the fragment shader divides by w instead of
// transforming each pixel's point (background.frag.glsl says why the near plane).
#include "frame.glsl"

layout(location = 0) noperspective out vec4 ray;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    vec4 near = frame.invViewProj * vec4(p, 0.0, 1.0);
    ray = vec4(near.xyz - frame.cameraPosition.xyz * near.w, near.w);
    gl_Position = vec4(p, 1.0, 1.0);
}
