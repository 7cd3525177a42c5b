// The one material module of every surface technique (forward, bump, normal, displacement, the
// parallax family): the base colour from an image or a function texture, through the
// material's mapping (uv, planar, cylindrical, spherical, cube, triplanar: mapping.glsl), its
// inverse and seam handling, and its filter (samplers, sat, reference: filters.glsl). Every
// choice is a specialization constant in the reserved range 40-47, every descriptor a fixed
// binding 1-5, the same in every technique (docs/architecture.md, "The material module";
// C++ side passes/material/surface_material.h), so a technique adds only what is its own
// (bindings 6-14, constant ids below 40) and a new texture source is written once, here.
//
//   binding 1  baseTexture   sampler2D (sRGB formats decode to linear)
//   binding 2  Mapping       MappingUniforms (material.glsl)
//   binding 3  SatTable      the texture's summed-area table (filters.glsl)
//   binding 4  SatMean
//   binding 5  solidTexture  sampler3D: a baked solid texture (solid_eval = "baked"), else a
//                            1x1x1 placeholder
//
// UBER (measurement only, texel-bench-frame, forward only): the mapping, inverse, seam, function
// texture and the sampler-family filter are read from the Mapping uniform and branched on at
// run time, as the forward shader did before these were constants; FILTER still picks the
// family.
#ifndef TEXEL_SURFACE_MATERIAL_GLSL
#define TEXEL_SURFACE_MATERIAL_GLSL
#include "filters.glsl"
#include "function_textures.glsl"
#include "mapping.glsl"
#include "material.glsl"
#include "solid_textures.glsl"
#include "solid_volume.glsl"

layout(constant_id = 40) const bool MATERIAL_UBER = false;
layout(constant_id = 41) const int MATERIAL_MAPPING = TEXEL_MAP_UV;          // TEXEL_MAP_*
layout(constant_id = 42) const int MATERIAL_INVERSE = TEXEL_INVERSE_EXACT;   // TEXEL_INVERSE_*
layout(constant_id = 43) const int MATERIAL_SEAM = TEXEL_SEAM_FIXED;         // TEXEL_SEAM_*
layout(constant_id = 44) const int MATERIAL_FUNCTION = TEXEL_FN_IMAGE;       // TEXEL_FN_*
layout(constant_id = 45) const int MATERIAL_FILTER = TEXEL_FILTER_TRILINEAR; // TEXEL_FILTER_*
// A solid texture (solid_textures.glsl) replaces the mapped one: TEXEL_SOLID_* (NONE: mapped).
layout(constant_id = 46) const int MATERIAL_SOLID = TEXEL_SOLID_NONE;
// The base colour is one grey channel (a grey baked volume, TEXEL_SOLID_GREY) and the material's
// colour is grey too (r = g = b; MaterialKey::grey): materialTint reads it as .rrr, the same
// numbers, so every channel of the shading after it (ambient, each grey light, a grey emission,
// the output) is the same arithmetic on the same values and lavapipe's compiler does it once,
// not three times (texel-bench-solid: ~8 % of the texture3d quad's frame).
layout(constant_id = 47) const bool MATERIAL_GREY = false;

layout(set = 0, binding = 1) uniform sampler2D baseTexture;
// binding 5, solidTexture: solid_volume.glsl.

// What the material may depend on at a fragment: the mesh's uv with its screen-space
// derivatives, the object-space position and normal (projection mappings, and solid or
// procedural textures later), the world position (the reference filter's pixel corners) and
// the side seen (triplanar orients each projection by it).
struct SurfacePoint {
    vec2 uv, duvdx, duvdy;
    vec3 objectPosition, objectNormal;
    vec3 worldPosition;
    bool frontFacing;
};

int materialMapping() { return MATERIAL_UBER ? mapping.mode.x : MATERIAL_MAPPING; }
int materialInverse() { return MATERIAL_UBER ? mapping.mode.y : MATERIAL_INVERSE; }
int materialSeam() { return MATERIAL_UBER ? mapping.mode.z : MATERIAL_SEAM; }
int materialFunction() { return MATERIAL_UBER ? mapping.mode.w : MATERIAL_FUNCTION; }
int materialSamplerFilter() { return MATERIAL_UBER ? mapping.filtering.x : MATERIAL_FILTER; }

// The unfiltered texture at uv: an image's texel (repeat wrapping) or a function's point value.
vec3 materialPointSample(int fn, vec2 uv) {
    if (fn != TEXEL_FN_IMAGE) return functionTexture(fn, uv, vec2(0.0), vec2(0.0));
    ivec2 size = textureSize(baseTexture, 0);
    ivec2 i = ivec2(floor(uv * vec2(size)));
    return texelFetch(baseTexture, ((i % size) + size) % size, 0).rgb;
}

// filter = reference: the texture integrated over the pixel's quadrilateral in texture space.
// Midpoint rule on an n x n grid of the bilinear parametrization p(s, t) of the quadrilateral,
// each sample weighted by |det dp/d(s, t)| (the texture-space area it stands for), so the result
// is the area-weighted average of the texels inside the quadrilateral as n grows.
vec3 materialReferenceFilter(int fn, vec2 uv, vec2 dx, vec2 dy, vec3 worldPosition) {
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
            sum += w * materialPointSample(fn, p);
            weights += w;
        }
    }
    return weights > 0.0 ? sum / weights : materialPointSample(fn, uv);
}

// The material's texture (image or function) at texture coordinate s (uv_scale and uv_rotate
// already applied) with its screen-space derivatives, filtered as material.filter says
// (docs/filtering.md). `implicitLod`: sample images with implicit derivatives (UV mapping, and
// the naive seam mode, whose point is to show what implicit derivatives do at the atan2 jump).
// A technique that moves s itself (the parallax family's hit) calls this with explicit
// derivatives. Every choice is uniform per draw, so derivatives taken in its branches are in
// uniform control flow.
vec3 materialTextureAt(vec2 uv, vec2 dx, vec2 dy, bool implicitLod, vec3 worldPosition) {
    int fn = materialFunction();
    if (MATERIAL_FILTER == TEXEL_FILTER_REFERENCE)
        return materialReferenceFilter(fn, uv, dx, dy, worldPosition);
    if (MATERIAL_FILTER == TEXEL_FILTER_SAT) {
        // Functions: the analytic box over the footprint's bounding box, which is what a SAT
        // computes.
        if (fn != TEXEL_FN_IMAGE) return functionTexture(fn, uv, dx, dy);
        return satFilter(uv, dx, dy, textureSize(baseTexture, 0));
    }
    int filterMode = materialSamplerFilter();
    if (fn != TEXEL_FN_IMAGE) {
        // Functions have no texels: nearest/bilinear are point samples; trilinear is the analytic
        // box over the footprint's bounding box; anisotropic splits it along the major axis.
        if (filterMode == TEXEL_FILTER_NEAREST || filterMode == TEXEL_FILTER_BILINEAR)
            return materialPointSample(fn, uv);
        if (filterMode == TEXEL_FILTER_ANISOTROPIC) return functionTextureAnisotropic(fn, uv, dx, dy);
        return functionTexture(fn, uv, dx, dy);
    }
    return implicitLod ? texture(baseTexture, uv).rgb : textureGrad(baseTexture, uv, dx, dy).rgb;
}

// A mapped coordinate, tiled by uv_scale and turned by uv_rotate (one linear map, applied to the
// derivatives too).
vec3 materialMappedAt(MappedUV m, bool implicitLod, vec3 worldPosition) {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    return materialTextureAt(t * m.uv, t * m.dx, t * m.dy, implicitLod, worldPosition);
}

// solid_eval = "baked": the solid texture's 3D image over the object-space box [-e, e]^3 (e =
// solid_bake_extent), sampled trilinearly through its 3D mip chain at the implicit level of
// detail (a minified texture is filtered); outside the box it holds its faces' texels, by the
// sampler's CLAMP_TO_EDGE (MaterialSamplers::solid) at every level. (A clamp of the coordinate
// to level 0's outer texel centres did the same at level 0 for a repeating sampler, at the price
// of a size query and six comparisons a fragment, and at coarser levels blended in the opposite
// face.) One division a fragment for the box's scale, not three.
// A grey texture's volume has one channel (TEXEL_SOLID_GREY): its red is the grey.
vec3 materialBakedSolid(vec3 p) {
    vec4 t = texture(solidTexture, solidVolumeCoord(p));
    // if/else, not a ternary over vectors of a constant (miscompiled: LAVAPIPE.md).
    if ((MATERIAL_SOLID & TEXEL_SOLID_GREY) != 0) return vec3(t.r);
    return t.rgb;
}

// A volume as a height (texture spectral3d with height = "solid") where a fragment sees it:
// materialBakedHeight (solid_volume.glsl) at the level trilinear filtering reads at object point p
// (textureQueryLod's, as imageHeightGradient's callers do for a height image). Implicit
// derivatives: call in uniform control flow.
vec4 materialBakedHeightSeen(vec3 p) {
    return materialBakedHeight(p, textureQueryLod(solidTexture, solidVolumeCoord(p)).x);
}

// texture = "sweep" (engine/scene/solid_texture.h): the 2D profile swept through the solid
// frame, extruded along its y axis (s = q.xz) or revolved about it (s = (|q.xz|, q.y)); the
// profile is a function texture (MATERIAL_FUNCTION, point-sampled) or the image at binding 1
// (implicit derivatives: the choice is uniform per draw, so this is uniform control flow).
vec3 materialSweep(vec3 p, bool revolve) {
    vec3 q = toSolidFrame(p);
    vec2 s = q.xz;
    if (revolve) s = vec2(length(q.xz), q.y);
    if (MATERIAL_FUNCTION != TEXEL_FN_IMAGE)
        return functionTexture(MATERIAL_FUNCTION, s, vec2(0.0), vec2(0.0));
    return texture(baseTexture, s).rgb;
}

// The material's solid texture (MATERIAL_SOLID != NONE) at x: the object-space point, or
// (u, v, 0) with solid_space = "uv" (the caller picks: materialAlbedo; the parallax family's hit).
vec3 materialSolidAt(vec3 x) {
    int kind = MATERIAL_SOLID & (TEXEL_SOLID_AT_UV - 1);
    if (kind == TEXEL_SOLID_BAKED) return materialBakedSolid(x);
    if (kind == TEXEL_SOLID_SWEEP)
        return materialSweep(x, (MATERIAL_SOLID & TEXEL_SOLID_REVOLVE) != 0);
    return solidTextureColor(kind, x);
}

// The draw's colour, which multiplies the material's base colour (materialAlbedo).
vec3 materialTint() {
    // if/else, not a ternary over vectors of a constant (miscompiled: LAVAPIPE.md).
    if (MATERIAL_GREY) return draw.color.rrr;
    return draw.color.rgb;
}

// The material's base colour at a surface point (before draw.color): the mapping picks the
// texture coordinate, then materialTextureAt.
vec3 materialAlbedo(SurfacePoint p) {
    // A solid texture needs no texture coordinate: the object point is its coordinate.
    if (MATERIAL_SOLID != TEXEL_SOLID_NONE) {
        // if/else, not a ternary over vectors of a constant (miscompiled: LAVAPIPE.md).
        vec3 x = p.objectPosition;
        if ((MATERIAL_SOLID & TEXEL_SOLID_AT_UV) != 0) x = vec3(p.uv, 0.0);
        return materialSolidAt(x);
    }
    int mode = materialMapping();
    bool lecture = materialInverse() == TEXEL_INVERSE_LECTURE;
    int seam = materialSeam();
    bool naive = seam == TEXEL_SEAM_NAIVE;
    vec3 P = p.worldPosition;
    vec3 q = toProjectionFrame(p.objectPosition);
    if (mode == TEXEL_MAP_UV) return materialMappedAt(MappedUV(p.uv, p.duvdx, p.duvdy), true, P);
    if (mode == TEXEL_MAP_PLANAR) return materialMappedAt(mapPlanar(q), naive, P);
    if (mode == TEXEL_MAP_CYLINDRICAL)
        return lecture ? materialMappedAt(mapCylindricalLecture(q), naive, P)
                       : materialMappedAt(mapCylindricalExact(q, seam), naive, P);
    if (mode == TEXEL_MAP_SPHERICAL)
        return lecture ? materialMappedAt(mapSphericalLecture(q), naive, P)
                       : materialMappedAt(mapSphericalExact(q, seam), naive, P);
    if (mode == TEXEL_MAP_CUBE) return materialMappedAt(mapCube(q, seam), naive, P);
    // Triplanar: the normal's side picks each projection's orientation (mapTriplanarAxis).
    vec3 nq = toProjectionFrameDirection(p.objectNormal);
    nq = p.frontFacing ? nq : -nq;
    vec3 w = triplanarWeights(nq, mapping.params.x);
    vec3 c = vec3(0.0);
    for (int i = 0; i < 3; ++i)
        c += w[i] * materialMappedAt(mapTriplanarAxis(q, nq, i), naive, P);
    return c;
}

#endif
