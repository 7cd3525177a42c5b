#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-envmap's BM_BackgroundAblation): shaders/envmap/
// background_ray.frag.glsl with one part replaced at a time. Macros (none: the production work):
//   IMPLICIT  texture() instead of textureLod(..., 0) (the view has level 0 alone either way)
//   CONSTANT  no tap: the face coordinate and layer as a colour (the face selection's cost stays)
//   NO_SELECT no face selection: layer 4 at (x, y) / z (not the picture: the selection's cost)
//   NO_CLAMP  direct display's output without frameOutput's clamp (the 8-bit attachment's
//             conversion clamps): the tap times intensity * exposure, one scalar
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(set = 0, binding = 11) uniform sampler2DArray envCubeLayers;

layout(location = 0) noperspective in vec3 cubeVector;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 c = cubeVector, a = abs(c);
    float sc, tc, ma, layer;
#ifdef NO_SELECT
    ma = a.z;
    layer = 4.0;
    sc = c.x;
    tc = -c.y;
#else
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
#endif
    vec2 st = vec2(sc, tc) * (0.5 / ma) + 0.5;
#if defined(CONSTANT)
    vec3 t = vec3(st, layer * 0.125);
#elif defined(IMPLICIT)
    vec3 t = texture(envCubeLayers, vec3(st, layer)).rgb;
#else
    vec3 t = textureLod(envCubeLayers, vec3(st, layer), 0.0).rgb;
#endif
#ifdef NO_CLAMP
    outColor = vec4(t * (TEXEL_DISPLAY ? env.params.x * frame.display.x : env.params.x), 1.0);
#else
    outColor = frameOutput(env.params.x * t);
#endif
}
