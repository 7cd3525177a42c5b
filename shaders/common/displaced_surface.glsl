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
#include "solid_textures.glsl"
#include "solid_volume.glsl"

// HEIGHT == TEXEL_HEIGHT_SOLID (procedural height): which solid texture is h (the material
// module's MATERIAL_SOLID: TEXEL_SOLID_NOISE .. NOISE2D, or TEXEL_SOLID_BAKED for texture
// spectral3d's volume), evaluated at the undisplaced object point P with the material's solid
// frame and numbers (the Mapping uniform, binding 2, read by every stage that displaces), or
// read from the volume (binding 5, solid_volume.glsl) at the level whose texels are as far
// apart as the generated vertices.
layout(constant_id = 12) const int SOLID_KIND = TEXEL_SOLID_NOISE;

// HEIGHT == TEXEL_HEIGHT_IMAGE: the height image (R32_SFLOAT with its mip chain), repeating
// over each tile of s.
layout(set = 0, binding = 6) uniform sampler2D heightMap;

mat2 heightTransform() { return mat2(draw.uvTransform.xy, draw.uvTransform.zw); }

// The explicit level of detail to read a height image at where generated vertices are
// `spacing` apart in (u, v): the level whose texels are that far apart (0 when the vertices
// are denser than the image), so a coarse mesh does not alias the image's detail.
float heightLod(float spacing) {
    mat2 t = heightTransform();
    vec2 size = vec2(textureSize(heightMap, 0));
    float texelsPerUv = max(length(t[0] * size), length(t[1] * size));
    return max(0.0, log2(texelsPerUv * spacing));
}

// F(u, v), object units along N; `lod` is used by height images only.
float heightOffset(int kind, vec2 uv, float lod) {
    vec2 s = heightTransform() * uv;
    float h = kind == TEXEL_HEIGHT_IMAGE ? textureLod(heightMap, s, lod).r : heightFieldValue(kind, s);
    return draw.technique.x * (h + draw.technique.y);
}

// (dF/du, dF/dv) = height_scale * T^T grad_s h (the bias drops out); built-in functions only
// (a height image's is the fragment shader's, with the level it is seen at).
vec2 heightOffsetGradient(int kind, vec2 uv) {
    mat2 t = heightTransform();
    return draw.technique.x * (transpose(t) * heightFieldGradient(kind, t * uv));
}

// max |F| over h in [0, 1].
float maxHeightOffset() {
    return abs(draw.technique.x) * max(abs(draw.technique.y), abs(1.0 + draw.technique.y));
}

// F of a solid height at the undisplaced object point P (the bump technique's h(P)); `lod` is
// read by a volume only.
float solidHeightOffset(vec3 p, float lod) {
    return draw.technique.x * (solidHeightValue(SOLID_KIND, p, lod) + draw.technique.y);
}

// P~(u, v) = P + F N in object space, evaluated with the seams closed. `spacing`: how far apart
// in (u, v) the generated vertices are, for the level a height image (heightLod) or a solid
// volume (solidVolumeLod, over the frame's larger speed |Pu| or |Pv|) is read at; functions
// ignore it. It depends on (u, v) and the spacing only, so a vertex shared by two patches reads
// the same level from both.
vec3 displacedPoint(int surface, int kind, vec2 uv, float spacing) {
    vec2 w = closeSeams(surface, uv);
    SurfaceFrame f = analyticFrame(surface, w);
    float offset;
    if (kind == TEXEL_HEIGHT_SOLID) {
        float lod = 0.0;
        if (isVolumeHeight(SOLID_KIND))
            lod = solidVolumeLod(spacing * max(length(f.pu), length(f.pv)));
        offset = solidHeightOffset(f.p, lod);
    } else {
        offset = heightOffset(kind, w, heightLod(spacing));
    }
    return f.p + offset * f.n;
}

// Point (a, b) of a grid of cells x cells over [0, 1]^2: the same floats wherever the point is
// generated (patch corners, both sides of a shared edge, the vertex path's grid).
vec2 gridPoint(ivec2 corner, ivec2 cells) { return vec2(corner) / vec2(cells); }

// The camera's clip space, or a shadow layer's (draw.technique.w) in a shadow pass.
mat4 clipFromWorld(bool shadow) {
    return shadow ? frame.shadowLayerViewProj[int(draw.technique.w)] : frame.viewProj;
}

#endif
