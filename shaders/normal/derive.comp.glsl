#version 460
#extension GL_GOOGLE_include_directive : require
// A tangent-space normal map derived from a height field (normal_map = "derived"), level 0 of
// an RGBA8 UNORM image, one invocation per texel, in the OpenGL green convention:
//   n = normalize(-a.x dh/ds, +a.y dh/dt, 1),  rgb = n * 0.5 + 0.5, alpha 1
// with s along the image's +x and t along +v (down the image): green = -a.y dh/d(up). dh/ds,
// dh/dt per unit of the tiled coordinate; `a` = height_scale * |uv_scale| / 2 (the built-in
// plane's |Pu| = |Pv| = 2): then on the plane this map is bump's normal of the same height keys
// (passes/normal/normal_map_generator.h). Like bump, the gradient is
//   IMAGE=1 (variant derive_image): central differences of the height image at binding 0 (its
//           red channel), one texel apart with repeat wrapping, dh/ds = (h[x+1] - h[x-1]) / 2 * width;
//   IMAGE=0 (variant derive_function): the built-in function HEIGHT's exact gradient
//           (height_fields.glsl) at the texel centres.
#include "height_fields.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

#if IMAGE
layout(set = 0, binding = 0) uniform sampler2D heightMap;
#else
layout(constant_id = 0) const int HEIGHT = TEXEL_HEIGHT_SINE;
#endif
layout(set = 0, binding = 1, rgba8) uniform writeonly image2DArray normalMap;

layout(push_constant) uniform Params {
    ivec2 size;    // the normal map's (= the height image's) size
    vec2 strength; // a
} pc;

#if IMAGE
float h(ivec2 p) {
    return texelFetch(heightMap, (p + pc.size) % pc.size, 0).r; // repeat
}
#endif

// dh/ds at texel p.
vec2 gradient(ivec2 p) {
#if IMAGE
    return 0.5 * vec2(pc.size) * vec2(h(p + ivec2(1, 0)) - h(p - ivec2(1, 0)),
                                      h(p + ivec2(0, 1)) - h(p - ivec2(0, 1)));
#else
    vec2 s = (vec2(p) + 0.5) / vec2(pc.size);
    if (HEIGHT == TEXEL_HEIGHT_SINE) return sineHeightGradient(s);
    if (HEIGHT == TEXEL_HEIGHT_DOME) return domeHeightGradient(s);
    return boxHeightGradient(s);
#endif
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, pc.size))) return;
    vec2 grad = gradient(p);
    vec3 n = normalize(vec3(-pc.strength.x * grad.x, pc.strength.y * grad.y, 1.0));
    imageStore(normalMap, ivec3(p, 0), vec4(n * 0.5 + 0.5, 1.0));
}
