#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (BackgroundMeasurement::rays, background_pass.h): the environment background
// where the view magnifies every face (background_ray.vert.glsl draws one triangle over the
// viewport): the pixel's cube vector selects the face by its major axis (the Vulkan spec's "Cube Map Face Selection" table), and the face's level 0 (a one-level
// 2D-array view of the cube: no level of detail) is read bilinearly there, clamped to the face's
// edge, times the intensity, written as the frame's output (frameOutput). The same texels and
// weights as background.frag.glsl's faces drawn as geometry, without their twelve triangles'
// edges across the screen (each edge shades its 4x4 blocks once per side on llvmpipe).
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(set = 0, binding = 11) uniform sampler2DArray envCubeLayers; // level 0 alone

layout(location = 0) noperspective in vec3 cubeVector;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 c = cubeVector, a = abs(c);
    // (sc, tc, |ma|) and the layer by the spec's table.
    float sc, tc, ma, layer;
    if (a.x >= a.y && a.x >= a.z) {
        ma = a.x;
        layer = c.x >= 0.0 ? 0.0 : 1.0;
        sc = c.x >= 0.0 ? -c.z : c.z;
        tc = -c.y;
    } else if (a.y >= a.z) {
        ma = a.y;
        layer = c.y >= 0.0 ? 2.0 : 3.0;
        sc = c.x;
        tc = c.y >= 0.0 ? c.z : -c.z;
    } else {
        ma = a.z;
        layer = c.z >= 0.0 ? 4.0 : 5.0;
        sc = c.z >= 0.0 ? c.x : -c.x;
        tc = -c.y;
    }
    vec2 st = vec2(sc, tc) * (0.5 / ma) + 0.5;
    outColor = frameOutput(env.params.x * textureLod(envCubeLayers, vec3(st, layer), 0.0).rgb);
}
