#version 460
// Test-only: compares uv.x with layer 0 (red) and layer 1 (green) of a depth array through a
// sampler2DArrayShadow, which needs the image's whole view to be a 2D_ARRAY view.
layout(set = 0, binding = 0) uniform sampler2DArrayShadow shadow;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
    const float ref = uv.x;
    color = vec4(texture(shadow, vec4(uv, 0.0, ref)), texture(shadow, vec4(uv, 1.0, ref)), 0, 1);
}
