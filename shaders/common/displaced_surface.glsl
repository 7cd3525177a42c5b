// The displaced surface of the displacement technique ("几何纹理": P~ = P + F N): a built-in
// parametric shape (parametric_surfaces.glsl) moved F(u, v) along its outward normal, with
//   F = height_scale * (h(T uv) + height_bias),  T = R(uv_rotate) diag(uv_scale),
// h a built-in height field (height_fields.glsl): the same F as the bump technique. Include
// after defining TEXEL_DRAW_TECHNIQUE_VEC4: draw.technique = (height_scale, height_bias,
// level scale, shadow layer).
#ifndef TEXEL_DISPLACED_SURFACE_GLSL
#define TEXEL_DISPLACED_SURFACE_GLSL
#include "frame.glsl"
#include "height_fields.glsl"
#include "parametric_surfaces.glsl"

mat2 heightTransform() { return mat2(draw.uvTransform.xy, draw.uvTransform.zw); }

// F(u, v), object units along N.
float heightOffset(int kind, vec2 uv) {
    return draw.technique.x * (heightFieldValue(kind, heightTransform() * uv) + draw.technique.y);
}

// (dF/du, dF/dv) = height_scale * T^T grad_s h (the bias drops out).
vec2 heightOffsetGradient(int kind, vec2 uv) {
    mat2 t = heightTransform();
    return draw.technique.x * (transpose(t) * heightFieldGradient(kind, t * uv));
}

// max |F| over h in [0, 1].
float maxHeightOffset() {
    return abs(draw.technique.x) * max(abs(draw.technique.y), abs(1.0 + draw.technique.y));
}

// P~(u, v) = P + F N in object space, evaluated with the seams closed.
vec3 displacedPoint(int surface, int kind, vec2 uv) {
    vec2 w = closeSeams(surface, uv);
    SurfaceFrame f = analyticFrame(surface, w);
    return f.p + heightOffset(kind, w) * f.n;
}

// Point (a, b) of a grid of cells x cells over [0, 1]^2: the same floats wherever the point is
// generated (patch corners, both sides of a shared edge, the vertex path's grid).
vec2 gridPoint(ivec2 corner, ivec2 cells) { return vec2(corner) / vec2(cells); }

// The camera's clip space, or a shadow layer's (draw.technique.w) in a shadow pass.
mat4 clipFromWorld(bool shadow) {
    return shadow ? frame.shadowLayerViewProj[int(draw.technique.w)] : frame.viewProj;
}

#endif
