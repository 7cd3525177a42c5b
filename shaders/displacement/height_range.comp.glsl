#version 460
#extension GL_GOOGLE_include_directive : require
// Level 0 of displacement's min-max chain (tess_error_pixels on a height image;
// passes/displacement/height_range.h), RGBA32F: texel (i, j) holds (-min, max, 0, 0) of h over
// one cell of the field, the bilinear patch between texel centres (i, j) .. (i+1, j+1) (its
// corners bound it: relief's quadtree cell, shaders/parallax/height_max.comp.glsl). passes/mipgen's
// per-channel max chain above it then holds in every texel -min and max of h over its node, so
// the control shader bounds a patch's relief with a few fetches instead of sampling it.
//   IMAGE=1: the corners are the height image's texels (repeat at the last row and column).
//   IMAGE=0: the built-in function HEIGHT at s = (i, j) / size.
#include "height_fields.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

#if IMAGE
layout(set = 0, binding = 0) uniform sampler2D heightMap;
#else
layout(constant_id = 0) const int HEIGHT = TEXEL_HEIGHT_SINE;
#endif
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray range;

layout(push_constant) uniform Params {
    ivec2 size; // of level 0
} pc;

float corner(ivec2 p) {
#if IMAGE
    return texelFetch(heightMap, p % pc.size, 0).r;
#else
    return heightFieldValue(HEIGHT, vec2(p) / vec2(pc.size));
#endif
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, pc.size))) return;
    vec4 c = vec4(corner(p), corner(p + ivec2(1, 0)), corner(p + ivec2(0, 1)),
                  corner(p + ivec2(1, 1)));
    float lo = min(min(c.x, c.y), min(c.z, c.w)), hi = max(max(c.x, c.y), max(c.z, c.w));
    imageStore(range, ivec3(p, 0), vec4(-lo, hi, 0.0, 0.0));
}
