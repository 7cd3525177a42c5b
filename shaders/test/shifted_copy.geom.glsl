#version 460
// Emits each triangle twice: unchanged in red, and moved by `shift` pixels in green.
layout(triangles) in;
layout(triangle_strip, max_vertices = 6) out;

layout(push_constant) uniform Push {
    vec2 corners[3];
    vec2 viewport;
    vec2 shift;
} pc;

layout(location = 0) out vec4 colour;

void main() {
    for (int copy = 0; copy < 2; ++copy) {
        const vec4 offset = vec4(copy * pc.shift / pc.viewport * 2.0, 0.0, 0.0);
        for (int i = 0; i < 3; ++i) {
            gl_Position = gl_in[i].gl_Position + offset;
            colour = copy == 0 ? vec4(1, 0, 0, 1) : vec4(0, 1, 0, 1);
            EmitVertex();
        }
        EndPrimitive();
    }
}
