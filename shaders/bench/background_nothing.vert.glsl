#version 460
// Measurement only (texel-bench-envmap's BM_Background and BM_BackgroundAblation): in place of
// shaders/envmap/background.vert.glsl, every vertex outside the clip volume (x > w), so the
// pass draws no fragment: the frame keeps the background pass's attachments, loads and clears,
// its uniforms and its readback, and the difference to the real frame is the drawing alone.
void main() {
    gl_Position = vec4(2.0, 2.0, 0.5, 1.0);
}
