#version 460
// Depth comparisons through a comparison sampler: red = the comparison at this pixel's own
// texel, green = one far outside the image (the border colour's depth).
layout(set = 0, binding = 0) uniform sampler2DShadow shadowMap;

layout(push_constant) uniform Push {
    vec2 viewport;
    float reference;
} pc;

layout(location = 0) out vec4 outColour;

void main() {
    const vec2 uv = gl_FragCoord.xy / pc.viewport;
    outColour = vec4(texture(shadowMap, vec3(uv, pc.reference)),
                     texture(shadowMap, vec3(uv + vec2(2.0, 0.0), pc.reference)), 0.0, 1.0);
}
