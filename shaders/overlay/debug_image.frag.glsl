#version 460
// texel-view's debug view of one graph image that is not window-sized (a texture's mip level, a
// shadow-map layer, a SAT), drawn into the display in place of the final picture. The image is
// scaled to fit the window by an integer factor when it is smaller (each texel a square of
// pixels: nothing is interpolated, so a pixel is exactly one texel) or shrunk when larger, and
// texel (i, j) is shown at pixels floor((p + 0.5) / scale) = (i, j), from the top left.
//
// What is shown is the stored value v in [0, 1] (clamped): the attachment is sRGB, so v is
// decoded here and the store encodes it back, and the pixel's byte is round(255 v). An sRGB
// texture's fetch has decoded it already (its bytes come back as they are stored).
//   SOURCE 0: a 2D image at a mip level (a texture, a height or normal map); one channel grey
//   SOURCE 1: one layer of a 2D array (a shadow map's depth)
//   SOURCE 2: a SAT (passes/sat's float layout: the sum of texel - mean over x' <= x, y' <= y),
//             shown normalized: (S + mean (x + 1) (y + 1)) / the whole image's sum, per channel
#ifndef SOURCE
#define SOURCE 0
#endif
layout(push_constant) uniform Params {
    ivec2 size;    // of the level shown, texels
    int level;     // mip level (SOURCE 0)
    int layer;     // array layer (SOURCE 1)
    float scale;   // window pixels per texel
    int channels;  // 1: grey from .r
    int decoded;   // 1: the fetch returns decoded values (an sRGB image): do not decode again
} params;
#if SOURCE == 0
layout(set = 0, binding = 0) uniform sampler2D source;
#elif SOURCE == 1
layout(set = 0, binding = 0) uniform sampler2DArray source;
#else
layout(set = 0, binding = 0, std430) readonly buffer SatTable { vec4 satValues[]; };
layout(set = 0, binding = 1, std430) readonly buffer SatMean { vec4 satMean; };
#endif

layout(location = 0) out vec4 outColor;

// sRGB decode (IEC 61966-2-1): the store encodes it back to v.
vec3 decodeSrgb(vec3 v) {
    return mix(v / 12.92, pow((v + 0.055) / 1.055, vec3(2.4)), greaterThan(v, vec3(0.04045)));
}

#if SOURCE == 2
vec4 satTrue(ivec2 c) {
    return satValues[c.y * params.size.x + c.x] + satMean * float((c.x + 1) * (c.y + 1));
}
#endif

void main() {
    const ivec2 t = ivec2(floor(gl_FragCoord.xy / params.scale));
    if (any(greaterThanEqual(t, params.size))) {
        outColor = vec4(0.02, 0.02, 0.02, 1.0); // outside the image
        return;
    }
#if SOURCE == 0
    vec4 v = texelFetch(source, t, params.level);
#elif SOURCE == 1
    vec4 v = texelFetch(source, ivec3(t, params.layer), 0);
#else
    vec4 v = satTrue(t) / max(satTrue(params.size - 1), vec4(1e-30));
#endif
    vec3 shown = params.channels == 1 ? v.rrr : v.rgb;
    shown = clamp(shown, 0.0, 1.0);
    if (params.decoded == 0) shown = decodeSrgb(shown);
    outColor = vec4(shown, 1.0);
}
