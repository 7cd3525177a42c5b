#version 460
// Resolve: linear HDR radiance -> display. The output attachment is sRGB, so the hardware
// applies the sRGB encoding; this shader only scales by exposure and maps the range.
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(push_constant) uniform Params {
    float exposure;
    int mode; // 0 clamp, 1 Reinhard, 2 ACES (Narkowicz 2015 fit)
} params;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 c = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * params.exposure;
    if (params.mode == 1) {
        c = c / (1.0 + c);
    } else if (params.mode == 2) {
        c = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
    }
    outColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
