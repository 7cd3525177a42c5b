#version 460
// height = "solid" with height_space = "object": the mesh drawn in its uv square (each triangle
// at its texture coordinates, gl_Position = 2 uv - 1, so texel (i, j) of the target is the
// point of uv ((i, j) + 1/2) / n; v = 0 is the image's top row), carrying the object-space point
// to the fragment shader, which evaluates the solid texture there
// (passes/procedural/procedural_height.h). w = 1: the interpolation is linear in uv, the
// triangle's own barycentric blend of its vertices' positions.
layout(location = 0) in vec3 position; // Vertex::position
layout(location = 1) in vec2 uv;       // Vertex::uv

layout(location = 0) out vec3 objectPosition;

void main() {
    objectPosition = position;
    gl_Position = vec4(2.0 * uv - 1.0, 0.0, 1.0);
}
