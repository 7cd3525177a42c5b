#version 460
// Places each generated vertex by its barycentrics and colours it with their squares: a
// non-linear function, so the rasterizer's linear interpolation between generated vertices
// reproduces it only as closely as the tessellation is fine (the test's evidence that it ran).
layout(triangles, equal_spacing, ccw) in;
layout(location = 0) out vec4 colour;

void main() {
    const vec3 b = gl_TessCoord;
    gl_Position = b.x * gl_in[0].gl_Position + b.y * gl_in[1].gl_Position +
                  b.z * gl_in[2].gl_Position;
    colour = vec4(b * b, 1.0);
}
