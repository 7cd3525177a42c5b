#version 460
// texel-view's debug view: a graph image of the frame shown in place of the final picture.
//   VIEW 0: the HDR target, linear radiance clamped to [0, 1] (no exposure, no tonemap)
//   VIEW 1: the depth buffer, linearized, on a log scale from near (white) to far (black):
//           z = near far / (far - d (far - near)) for Vulkan's [0, 1] depth d of a perspective
//           projection, shown as 1 - log(z / near) / log(far / near)
// The attachment is sRGB: what is written here is encoded on store.
layout(constant_id = 0) const int VIEW = 0;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(push_constant) uniform Params {
    float near;
    float far;
} params;

layout(location = 0) out vec4 outColor;

void main() {
    const vec4 texel = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
    if (VIEW == 0) {
        outColor = vec4(clamp(texel.rgb, 0.0, 1.0), 1.0);
    } else {
        const float n = params.near, f = params.far;
        const float z = n * f / (f - texel.r * (f - n));
        const float g = clamp(1.0 - log(z / n) / log(f / n), 0.0, 1.0);
        outColor = vec4(g, g, g, 1.0);
    }
}
