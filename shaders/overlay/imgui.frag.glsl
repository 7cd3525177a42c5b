#version 460
// The vertex colour times the font atlas (white glyphs, coverage in alpha). ImGui's solid
// shapes (window backgrounds, frames, most of the panel's pixels) point every vertex at the
// atlas's white texel, where the product is the colour itself: they are drawn with
// SAMPLE_ATLAS false, which skips the texture fetch (on llvmpipe the fetch, not the blend, is
// most of a fragment's cost; LAVAPIPE.md).
layout(constant_id = 1) const bool SAMPLE_ATLAS = true;
layout(set = 0, binding = 0) uniform sampler2D atlas;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 outColor;

void main() {
    // if/else, not a ternary over vectors (a specialization-constant ternary is miscompiled).
    if (SAMPLE_ATLAS) {
        outColor = color * texture(atlas, uv);
    } else {
        outColor = color;
    }
}
