#version 460
#extension GL_GOOGLE_include_directive : require
// The environment's cube drawn as what it is: six square faces around the eye at infinity,
// two triangles each (36 vertices, no buffer). Corner (s, t) of layer L is the cube-texture
// point of the Vulkan spec's face-selection table at that texel position (environment.glsl,
// envCubeFacePoint: the face is the plane |r_major| = 1, not normalized), turned back by the
// environment's rotation into world space, and projected as a direction (w = 0: the camera's
// translation drops out) onto the far plane (z = w: depth 1). A face is a plane, so the
// rasterizer's perspective-correct interpolation of its (s, t) gives each pixel the exact face
// coordinate of its view ray, which the fragment shader reads from the cube's faces as a 2D
// array (background.frag.glsl): no per-pixel face selection, no seamless-cube filtering.
// The clipper cuts the faces behind the eye (w < 0) along the frustum's sides: no face plane
// passes through the eye, so no clipped corner has w = 0.
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(location = 0) out vec2 faceST;      // (s, t) in [0, 1]^2, s right, t down, as stored
layout(location = 1) flat out int faceLayer; // the cube layer (face)

void main() {
    int layer = gl_VertexIndex / 6, k = gl_VertexIndex % 6;
    int corner = k < 3 ? k : 6 - k; // triangles (0, 1, 2), (3, 2, 1) of the face's corners
    vec2 st = vec2(corner & 1, corner >> 1);
    // The face's corner as an environment direction, then the world direction that envRotate
    // turns into it: the rotation by the opposite angle.
    vec3 world = envRotate(envCubeFacePoint(layer, 2.0 * st - 1.0),
                           vec2(env.rotation.x, -env.rotation.y));
    vec4 clip = frame.viewProj * vec4(world, 0.0);
    gl_Position = vec4(clip.xy, clip.w, clip.w);
    faceST = st;
    faceLayer = layer;
}
