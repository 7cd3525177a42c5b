#version 460
// The vertex colour times the font atlas (white glyphs, coverage in alpha).
layout(set = 0, binding = 0) uniform sampler2D atlas;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = color * texture(atlas, uv);
}
