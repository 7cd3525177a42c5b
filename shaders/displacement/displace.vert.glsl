#version 460
#extension GL_GOOGLE_include_directive : require
// Displacement by vertex texturing (the lecture's "GPU Displacement map"): a dense grid of
// GRID_U x GRID_V cells over the shape's (u, v) square, two triangles a cell, generated from
// gl_VertexIndex (no vertex buffer); each vertex is moved along the exact normal by the height
// field at its (u, v), P~ = P + F N. Grid points come from gridPoint(), so every cell computes
// a shared vertex from the same integers and the mesh is closed.
// CAPTURE (a build variant, tests only): as in displace.tese.glsl.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "displaced_surface.glsl"

layout(constant_id = 0) const int SURFACE = TEXEL_SURFACE_PLANE;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;
layout(constant_id = 4) const int GRID_U = 256;
layout(constant_id = 5) const int GRID_V = 256;
layout(constant_id = 10) const bool SHADOW = false;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 objectPosition; // P~, for the material module's mappings

#ifdef CAPTURE
layout(set = 0, binding = 7, std430) buffer Captured {
    uint count;
    uint capacity;
    uint pad0, pad1;
    vec4 points[];
} captured;
#endif

// The corners of a cell's two triangles, wound like the tessellator's triangles (front faces
// outward; clockwise in (u, v) as the shapes are parametrized with Pv x Pu outward), split
// along the (1, 0)-(0, 1) diagonal (closer to the tessellator's image than the other one).
const ivec2 kCorners[6] = ivec2[6](ivec2(0, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 0),
                                   ivec2(0, 1), ivec2(1, 1));

void main() {
    int cellIndex = gl_VertexIndex / 6;
    ivec2 cell = ivec2(cellIndex % GRID_U, cellIndex / GRID_U);
    vec2 p = gridPoint(cell + kCorners[gl_VertexIndex % 6], ivec2(GRID_U, GRID_V));
    uv = p;
    // A height image or volume at the level whose texels are a cell apart.
    objectPosition = displacedPoint(SURFACE, HEIGHT, p, 1.0 / float(GRID_U));
    vec4 world = draw.model * vec4(objectPosition, 1.0);
    worldPosition = world.xyz;
    gl_Position = clipFromWorld(SHADOW) * world;
#ifdef CAPTURE
    uint slot = atomicAdd(captured.count, 1u);
    if (slot < captured.capacity) {
        captured.points[2 * slot] = vec4(p, 0.0, 0.0);
        captured.points[2 * slot + 1] = world;
    }
#endif
}
