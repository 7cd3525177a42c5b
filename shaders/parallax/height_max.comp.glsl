#version 460
#extension GL_GOOGLE_include_directive : require
// Level 0 of relief's max-mip quadtree (relief_accel = "quadtree"; passes/parallax/height_max.h),
// RGBA32F: texel (i, j) holds h at the four corners of one cell of the field, (i, j), (i+1, j),
// (i, j+1), (i+1, j+1) in r, g, b, a. The surface the quadtree search traces is, in each cell,
// the bilinear interpolation of its corners; so their maximum bounds it exactly, and the
// per-channel max chain above (passes/mipgen, MipFilter::Max) has in max(r, g, b, a) the
// bound of every node. Built as:
//   IMAGE=1 (variant height_max_image): the corners are the height image's texels (repeat
//           wrapping at the last row and column): the cells lie between its texel centres,
//           where the level-0 bilinear surface is exactly this interpolation. DEPTH_MAP (push
//           constant): the image stores 1 - h.
//   IMAGE=0 (variant height_max_function): the built-in function HEIGHT (height_fields.glsl) at
//           the corners s = (i, j) / size: the traced surface is its bilinear interpolation on
//           that grid (256^2 a tile; within 1e-3 of h for box's steepest ramp, 4e-5 for sine).
#include "height_fields.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

#if IMAGE
layout(set = 0, binding = 0) uniform sampler2D heightMap;
#else
layout(constant_id = 0) const int HEIGHT = TEXEL_HEIGHT_SINE;
#endif
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray corners;

layout(push_constant) uniform Params {
    ivec2 size;    // of level 0 (the height image's, or the function's grid)
    uint depthMap; // IMAGE: the image holds 1 - h
} pc;

float corner(ivec2 p) {
#if IMAGE
    float v = texelFetch(heightMap, p % pc.size, 0).r; // repeat
    return pc.depthMap != 0u ? 1.0 - v : v;
#else
    return heightFieldValue(HEIGHT, vec2(p) / vec2(pc.size));
#endif
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, pc.size))) return;
    imageStore(corners, ivec3(p, 0),
               vec4(corner(p), corner(p + ivec2(1, 0)), corner(p + ivec2(0, 1)),
                    corner(p + ivec2(1, 1))));
}
