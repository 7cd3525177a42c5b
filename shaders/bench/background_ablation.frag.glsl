#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-envmap's BM_BackgroundAblation): shaders/envmap/
// background.frag.glsl with one part replaced at a time, substituted for it while a renderer
// makes its pipelines. Macros (none: the production shader's work):
//   LOD0      textureLod(..., 0): no implicit level of detail (wrong where minified)
//   FETCH     texelFetch of level 0 at the nearest texel: no filtering, no level of detail
//   CONSTANT  no tap: the face coordinate as a colour
//   NO_OUTPUT the tap written as it is (no intensity, exposure nor clamp)
//   NO_CLAMP  intensity and exposure as in frameOutput, no clamp (the 8-bit UNORM attachment's
//             conversion clamps)
//   ONE_SCALE one factor (the exposure's uniform standing in for intensity x exposure), no clamp
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(set = 0, binding = 11) uniform sampler2DArray envCubeLayers;

layout(location = 0) in vec2 faceST;
layout(location = 1) flat in int faceLayer;
layout(location = 0) out vec4 outColor;

void main() {
#if defined(CONSTANT)
    vec3 c = vec3(faceST, 0.5);
#elif defined(LOD0)
    vec3 c = textureLod(envCubeLayers, vec3(faceST, faceLayer), 0.0).rgb;
#elif defined(FETCH)
    ivec2 size = textureSize(envCubeLayers, 0).xy;
    ivec2 i = min(ivec2(faceST * vec2(size)), size - 1);
    vec3 c = texelFetch(envCubeLayers, ivec3(i, faceLayer), 0).rgb;
#else
    vec3 c = texture(envCubeLayers, vec3(faceST, faceLayer)).rgb;
#endif
#if defined(NO_OUTPUT)
    outColor = vec4(c, 1.0);
#elif defined(NO_CLAMP)
    outColor = vec4(env.params.x * c * frame.display.x, 1.0);
#elif defined(ONE_SCALE)
    outColor = vec4(c * frame.display.x, 1.0);
#else
    outColor = frameOutput(env.params.x * c);
#endif
}
