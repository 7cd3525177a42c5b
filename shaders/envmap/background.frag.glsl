#version 460
#extension GL_GOOGLE_include_directive : require
// The environment behind everything (background.vert.glsl draws the cube's faces at
// infinity): the face's texel at the pixel's (s, t), trilinear by the implicit level of detail
// of (s, t) on the face, times the intensity, written as the frame's output (frameOutput: HDR
// radiance, or with direct display what the tonemap pass would make of it). The cube is read
// as a 2D array of its six faces (binding 11, Image::arrayView; level 0 alone where the view
// magnifies every face: passes/envmap/background_level.h): one 2D tap a
// pixel, where a cube lookup would select the face per pixel and filter across face edges.
// Along a face's edge the bilinear footprint clamps to that face instead (half a texel of the
// level read).
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(set = 0, binding = 11) uniform sampler2DArray envCubeLayers;

layout(location = 0) in vec2 faceST;
layout(location = 1) flat in int faceLayer;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = frameOutput(env.params.x * texture(envCubeLayers, vec3(faceST, faceLayer)).rgb);
}
