#version 460
#extension GL_GOOGLE_include_directive : require
// Displacement by tessellation, evaluation stage: the generated point's (u, v) in its cell,
// moved along the exact normal of the built-in shape by the height field evaluated there
// (P~ = P + F N): a built-in function exactly, a height image with an explicit level of
// detail from the generated vertices' spacing (below).
// The cell's parameters are interpolated as c0 (1 - x) + c1 x, which gives c0 and c1 exactly
// at x = 0 and 1: points on a shared edge are the same floats from both patches.
// CAPTURE (a build variant, tests only): every evaluated vertex also appends (u, v) and P~
// (world) to a storage buffer, for the CPU to check against P + F N.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "displaced_surface.glsl"

layout(quads, fractional_odd_spacing, ccw) in;

layout(constant_id = 0) const int SURFACE = TEXEL_SURFACE_PLANE;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;
layout(constant_id = 4) const int GRID_U = 16;
layout(constant_id = 5) const int GRID_V = 16;
layout(constant_id = 6) const float MAX_LEVEL = 64.0;
layout(constant_id = 7) const float UNIFORM_LEVEL = 0.0;
layout(constant_id = 10) const bool SHADOW = false;

layout(location = 0) patch in int patchIndex; // from the control stage

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 objectPosition; // P~, for the material module's mappings

#ifdef CAPTURE
layout(set = 0, binding = 7, std430) buffer Captured {
    uint count;
    uint capacity;
    uint pad0, pad1;
    vec4 points[]; // pairs: (u, v, 0, 0), (P~ world, 1)
} captured;
#endif

void main() {
    const ivec2 cells = ivec2(GRID_U, GRID_V);
    ivec2 cell = ivec2(patchIndex % GRID_U, patchIndex / GRID_U);
    vec2 c0 = gridPoint(cell, cells), c1 = gridPoint(cell + ivec2(1), cells);
    precise vec2 x = gl_TessCoord.xy;
    precise vec2 p = c0 * (1.0 - x) + c1 * x;
    uv = p;
    // A height image's or volume's level from the spacing of the generated vertices, the same
    // for every patch sharing a vertex: an edge's from that edge's level (the neighbour has the
    // same), a corner's from the finest level (as the control shader's), the inside's from the
    // inner levels.
    float level = max(gl_TessLevelInner[0], gl_TessLevelInner[1]);
    bool onU = x.x == 0.0 || x.x == 1.0, onV = x.y == 0.0 || x.y == 1.0;
    if (onU && onV) {
        level = UNIFORM_LEVEL > 0.0 ? UNIFORM_LEVEL : MAX_LEVEL;
    } else if (onU) {
        level = x.x == 0.0 ? gl_TessLevelOuter[0] : gl_TessLevelOuter[2];
    } else if (onV) {
        level = x.y == 0.0 ? gl_TessLevelOuter[1] : gl_TessLevelOuter[3];
    }
    objectPosition = displacedPoint(SURFACE, HEIGHT, p, 1.0 / (float(GRID_U) * level));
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
