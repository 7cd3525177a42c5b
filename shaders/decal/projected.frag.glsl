#version 460
#extension GL_GOOGLE_include_directive : require
// Projected decals (passes/decal): a screen-space decal. Each pixel the box covers reads the
// frame's depth, goes back to the point the opaque techniques drew there (the depth and the
// pixel's centre in clip space, times (viewProj * model)^-1: world, then box coordinates), and
// is discarded outside the box. Inside, the pattern tints what is there: the colour blend is
// multiplicative (dst * mix(1, colour * tint, alpha)), so the surface's lighting and shadows
// are kept and pixels outside the box are exactly untouched. PATTERN is TEXEL_DECAL_*;
// variants: IMAGE=0 the built-in functions, IMAGE=1 an image pattern at binding 2.
#define PATTERN_BINDING 2
#include "frame.glsl"
#include "patterns.inc"

layout(constant_id = 0) const int PATTERN = TEXEL_DECAL_SOLID;

layout(set = 0, binding = 1) uniform sampler2D depthMap;

layout(location = 0) flat in mat4 clipToBox;

layout(location = 0) out vec4 outColor; // the multiplier of what is drawn

void main() {
    float depth = texelFetch(depthMap, ivec2(gl_FragCoord.xy), 0).r;
    vec2 ndc = gl_FragCoord.xy / vec2(textureSize(depthMap, 0)) * 2.0 - 1.0;
    vec4 box = clipToBox * vec4(ndc, depth, 1.0);
    box.xyz /= box.w;
    // The image's footprint: where the depth jumps (a silhouette behind the box) one screen
    // derivative of (s, t) is huge, so both are shortened to the smaller one -- the finer mip
    // level -- rather than blurring the pattern along every edge. Taken before the discard
    // (uniform control flow).
    vec2 dx = dFdx(box.xy), dy = dFdy(box.xy);
    float fine = min(dot(dx, dx), dot(dy, dy));
    dx *= sqrt(fine / max(dot(dx, dx), 1e-30));
    dy *= sqrt(fine / max(dot(dy, dy), 1e-30));
    if (any(lessThan(box.xy, vec2(0.0))) || any(greaterThan(box.xy, vec2(1.0))) ||
        abs(box.z) > 0.5)
        discard;
    vec4 pattern = decalPattern(PATTERN, box.xy, dx, dy);
    float alpha = pattern.a * draw.color.a;
    outColor = vec4(mix(vec3(1.0), draw.color.rgb * pattern.rgb, alpha), 1.0);
}
