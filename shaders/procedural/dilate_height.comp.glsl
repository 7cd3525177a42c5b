#version 460
// The height rasterized over the mesh's uv (bake_height_object.frag.glsl) made level 0 of the
// baked height image: a covered texel (alpha 1) is copied; an uncovered one takes the value of
// the nearest covered texel within `radius` texels (Chebyshev window, nearest by Euclidean
// distance, the first in row order on a tie; alpha 0.5), so bilinear taps and the mip chain's boxes at a
// chart's border (a uv seam) read the chart's own heights rather than the clear value; farther
// texels are (0, 0, 0, 0). One invocation per texel, 8x8 groups.
layout(local_size_x = 8, local_size_y = 8) in;

layout(push_constant) uniform Dilate {
    ivec2 size;
    int radius;
} dilate;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D rasterized;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D heightImage;

void main() {
    ivec2 i = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(i, dilate.size))) return;
    vec4 h = imageLoad(rasterized, i);
    if (h.a == 0.0) {
        int best = dilate.radius * dilate.radius * 2 + 1;
        h = vec4(0.0);
        for (int y = -dilate.radius; y <= dilate.radius; ++y)
            for (int x = -dilate.radius; x <= dilate.radius; ++x) {
                ivec2 j = i + ivec2(x, y);
                if (any(lessThan(j, ivec2(0))) || any(greaterThanEqual(j, dilate.size))) continue;
                int d = x * x + y * y;
                if (d >= best) continue;
                vec4 c = imageLoad(rasterized, j);
                if (c.a == 0.0) continue;
                best = d, h = vec4(c.rgb, 0.5); // alpha 0.5: dilated
            }
    }
    imageStore(heightImage, i, h);
}
