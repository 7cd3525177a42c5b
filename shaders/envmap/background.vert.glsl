#version 460
// One triangle covering the viewport at the far plane (z = w: depth 1), so the background is
// drawn where the depth test against the cleared far depth passes: everywhere no surface is.
layout(location = 0) out vec2 ndc;
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    ndc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
