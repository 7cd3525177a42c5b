#version 460
#extension GL_GOOGLE_include_directive : require
// Projected decals (passes/decal): the decal's box, the unit box [0, 1]^2 x [-1/2, 1/2] of
// (s, t, d / depth) placed by draw.model (box -> world), drawn by its 36 corners from
// gl_VertexIndex. The fragment shader needs clip -> box, the inverse of the whole chain, made
// here once per vertex rather than per pixel.
#include "frame.glsl"

layout(location = 0) flat out mat4 clipToBox;

// 12 triangles of the unit cube, corners as bits (x = bit 0, y = bit 1, z = bit 2), front faces
// outside (in the pipeline's sense, through the y-flipped projection) for a right-handed box.
const int kCorners[36] = int[](0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3,
                               6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5);

void main() {
    int c = kCorners[gl_VertexIndex];
    vec3 box = vec3(c & 1, (c >> 1) & 1, float((c >> 2) & 1) - 0.5);
    clipToBox = inverse(frame.viewProj * draw.model);
    gl_Position = frame.viewProj * draw.model * vec4(box, 1.0);
}
