#version 460
// One triangle given in pixels by push constants (no vertex buffer). Colour = the vertex's
// barycentric one-hot, so the interpolated colour is the fragment's barycentrics.
layout(push_constant) uniform Push {
    vec2 corners[3]; // pixels, y down (row 0 at the top)
    vec2 viewport;   // pixels
    vec2 shift;      // pixels, used by the geometry shader
} pc;

layout(location = 0) out vec4 colour;

void main() {
    gl_Position = vec4(pc.corners[gl_VertexIndex] / pc.viewport * 2.0 - 1.0, 0.0, 1.0);
    colour = vec4(gl_VertexIndex == 0, gl_VertexIndex == 1, gl_VertexIndex == 2, 1.0);
}
