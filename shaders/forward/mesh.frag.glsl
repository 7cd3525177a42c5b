#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's fragment shader. Every choice that is uniform per draw -- the mapping, its
// inverse and seam handling, the function texture and the filter -- is a specialization
// constant, so each pipeline (ForwardPass keeps one per combination its draws use) holds only
// its own path: lavapipe folds the constants when it compiles the pipeline, and pays for every
// branch left in a shader, taken or not. The filter families (samplers / sat / reference) are
// branches on FILTER like the rest.
//
// UBER (measurement only, texel-bench-frame): the mapping, inverse, seam, function texture and
// the sampler-family filter are read from the Mapping uniform (material.glsl) and branched on
// at run time, as the shader did before these were constants; FILTER still picks the family.
#include "filters.glsl"
#include "function_textures.glsl"
#include "lighting.glsl"
#include "mapping.glsl"
#include "material.glsl"

layout(constant_id = 0) const bool UBER = false;
layout(constant_id = 1) const int MAPPING = TEXEL_MAP_UV;        // TEXEL_MAP_*
layout(constant_id = 2) const int INVERSE = TEXEL_INVERSE_EXACT; // TEXEL_INVERSE_*
layout(constant_id = 3) const int SEAM = TEXEL_SEAM_FIXED;       // TEXEL_SEAM_*
layout(constant_id = 4) const int FUNCTION = TEXEL_FN_IMAGE;     // TEXEL_FN_*
layout(constant_id = 5) const int FILTER = TEXEL_FILTER_TRILINEAR; // TEXEL_FILTER_*

int mappingMode() { return UBER ? mapping.mode.x : MAPPING; }
int inverseMode() { return UBER ? mapping.mode.y : INVERSE; }
int seamMode() { return UBER ? mapping.mode.z : SEAM; }
int functionOf() { return UBER ? mapping.mode.w : FUNCTION; }
int samplerFilter() { return UBER ? mapping.filtering.x : FILTER; }

layout(set = 0, binding = 1) uniform sampler2D baseTexture; // sRGB formats decode to linear

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 objectPosition;
layout(location = 4) in vec3 objectNormal;

layout(location = 0) out vec4 outColor; // linear HDR radiance

// The unfiltered texture at uv: an image's texel (repeat wrapping) or a function's point value.
vec3 pointSample(int fn, vec2 uv) {
    if (fn != TEXEL_FN_IMAGE) return functionTexture(fn, uv, vec2(0.0), vec2(0.0));
    ivec2 size = textureSize(baseTexture, 0);
    ivec2 i = ivec2(floor(uv * vec2(size)));
    return texelFetch(baseTexture, ((i % size) + size) % size, 0).rgb;
}

// filter = reference: the texture integrated over the pixel's quadrilateral in texture space.
// Midpoint rule on an n x n grid of the bilinear parametrization p(s, t) of the quadrilateral,
// each sample weighted by |det dp/d(s, t)| (the texture-space area it stands for), so the result
// is the area-weighted average of the texels inside the quadrilateral as n grows.
vec3 referenceFilter(int fn, vec2 uv, vec2 dx, vec2 dy) {
    vec2 c[4];
    pixelCornerUVs(worldPosition, uv, dx, dy, c);
    vec2 density = fn == TEXEL_FN_IMAGE ? vec2(textureSize(baseTexture, 0)) : vec2(16.0);
    int n = referenceSamplesPerAxis(c, density);
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int j = 0; j < n; ++j) {
        float t = (float(j) + 0.5) / float(n);
        for (int i = 0; i < n; ++i) {
            float s = (float(i) + 0.5) / float(n);
            vec2 p = mix(mix(c[0], c[1], s), mix(c[3], c[2], s), t);
            vec2 ds = mix(c[1] - c[0], c[2] - c[3], t), dt = mix(c[3] - c[0], c[2] - c[1], s);
            float w = abs(ds.x * dt.y - ds.y * dt.x);
            sum += w * pointSample(fn, p);
            weights += w;
        }
    }
    return weights > 0.0 ? sum / weights : pointSample(fn, uv);
}

// The material's texture (image or function) at a mapped coordinate, tiled by uv_scale and turned
// by uv_rotate (one linear map, applied to the derivatives too), filtered as material.filter says
// (docs/filtering.md). `implicitLod`: sample images with implicit derivatives (UV mapping, and
// the naive seam mode, whose point is to show what implicit derivatives do at the atan2 jump).
// Every choice is uniform per draw, so derivatives taken in its branches are in uniform control
// flow.
vec3 albedoAt(MappedUV m, bool implicitLod) {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    vec2 uv = t * m.uv, dx = t * m.dx, dy = t * m.dy;
    int fn = functionOf();
    if (FILTER == TEXEL_FILTER_REFERENCE) return referenceFilter(fn, uv, dx, dy);
    if (FILTER == TEXEL_FILTER_SAT) {
        // Functions: the analytic box over the footprint's bounding box, which is what a SAT
        // computes.
        if (fn != TEXEL_FN_IMAGE) return functionTexture(fn, uv, dx, dy);
        return satFilter(uv, dx, dy, textureSize(baseTexture, 0));
    }
    int filterMode = samplerFilter();
    if (fn != TEXEL_FN_IMAGE) {
        // Functions have no texels: nearest/bilinear are point samples; trilinear is the analytic
        // box over the footprint's bounding box; anisotropic splits it along the major axis.
        if (filterMode == TEXEL_FILTER_NEAREST || filterMode == TEXEL_FILTER_BILINEAR) return pointSample(fn, uv);
        if (filterMode == TEXEL_FILTER_ANISOTROPIC) return functionTextureAnisotropic(fn, uv, dx, dy);
        return functionTexture(fn, uv, dx, dy);
    }
    return implicitLod ? texture(baseTexture, uv).rgb : textureGrad(baseTexture, uv, dx, dy).rgb;
}

vec3 mappedAlbedo() {
    int mode = mappingMode();
    bool lecture = inverseMode() == TEXEL_INVERSE_LECTURE;
    int seam = seamMode();
    bool naive = seam == TEXEL_SEAM_NAIVE;
    vec3 q = toProjectionFrame(objectPosition);
    if (mode == TEXEL_MAP_UV) return albedoAt(implicitGradients(uv), true);
    if (mode == TEXEL_MAP_PLANAR) return albedoAt(mapPlanar(q), naive);
    if (mode == TEXEL_MAP_CYLINDRICAL)
        return lecture ? albedoAt(mapCylindricalLecture(q), naive) : albedoAt(mapCylindricalExact(q, seam), naive);
    if (mode == TEXEL_MAP_SPHERICAL)
        return lecture ? albedoAt(mapSphericalLecture(q), naive) : albedoAt(mapSphericalExact(q, seam), naive);
    if (mode == TEXEL_MAP_CUBE) return albedoAt(mapCube(q, seam), naive);
    // Triplanar: the normal's side picks each projection's orientation (mapTriplanarAxis).
    vec3 nq = toProjectionFrameDirection(objectNormal);
    nq = gl_FrontFacing ? nq : -nq;
    vec3 w = triplanarWeights(nq, mapping.params.x);
    vec3 c = vec3(0.0);
    for (int i = 0; i < 3; ++i)
        c += w[i] * albedoAt(mapTriplanarAxis(q, nq, i), naive);
    return c;
}

void main() {
    vec3 albedo = mappedAlbedo() * draw.color.rgb;
    vec3 n = gl_FrontFacing ? worldNormal : -worldNormal;
    outColor = vec4(blinnPhong(albedo, worldPosition, n), 1.0);
}
