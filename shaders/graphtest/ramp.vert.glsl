#version 460
// Test-only: a full-screen triangle whose depth equals uv.x, so a depth test against a cleared
// value splits the screen at a known column.
layout(location = 0) out vec2 uv;

void main() {
    const vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2); // (0,0) (2,0) (0,2)
    uv = p;
    // w = 1, so depth interpolates linearly in screen space: z = uv.x at every pixel. The part
    // past x = 1 (z > 1) is clipped exactly at the right edge of the screen.
    gl_Position = vec4(p * 2.0 - 1.0, p.x, 1.0);
}
