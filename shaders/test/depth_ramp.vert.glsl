#version 460
// A full-viewport quad (two triangles, no vertex buffer) whose depth rises linearly from
// `left` at the left edge to `right` at the right edge.
layout(push_constant) uniform Push {
    float left;
    float right;
} pc;

void main() {
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1),
                                   vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    const vec2 p = corners[gl_VertexIndex];
    gl_Position = vec4(p, mix(pc.left, pc.right, p.x * 0.5 + 0.5), 1.0);
}
