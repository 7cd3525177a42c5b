#version 460
#extension GL_GOOGLE_include_directive : require
// A planar mirror by the lecture's virtual viewpoint (虚视点): the scene was rendered for the
// camera reflected about the mirror's plane (with that plane as an oblique near plane, so
// nothing behind the mirror is drawn), and a point X seen in the mirror projects there where its
// mirror image R X projects for the real camera: the mirror's own pixel. So the reflection is
// read at the fragment's screen position, scaled to the mirror image's size.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"

layout(set = 0, binding = 6) uniform sampler2D reflection;

layout(location = 0) out vec4 outColor; // linear HDR radiance

void main() {
    vec2 uv = gl_FragCoord.xy * draw.technique.xy; // 1 / the view's extent
    outColor = vec4(draw.technique.z * draw.color.rgb * textureLod(reflection, uv, 0.0).rgb, 1.0);
}
