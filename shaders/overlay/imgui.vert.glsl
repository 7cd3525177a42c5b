#version 460
// Dear ImGui's triangles (ImDrawVert: position in window pixels, uv into the font atlas, an
// sRGB colour as 4 bytes) onto the display image.
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColor;

layout(push_constant) uniform Push {
    vec2 scale;     // 2 / display size: pixels to [0, 2]
    vec2 translate; // -1: to clip space's [-1, 1]
} pc;

// ImGui's colours are sRGB-encoded; an sRGB attachment encodes what the shader writes, so the
// colour is decoded first (else every panel colour would come out too light).
layout(constant_id = 0) const bool DECODE_SRGB = true;

layout(location = 0) out vec2 uv;
layout(location = 1) out vec4 color;

vec3 srgbToLinear(vec3 c) {
    // IEC 61966-2-1's EOTF.
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    uv = inUv;
    color = inColor;
    if (DECODE_SRGB) color.rgb = srgbToLinear(inColor.rgb);
    gl_Position = vec4(inPosition * pc.scale + pc.translate, 0.0, 1.0);
}
