// A baked solid texture's 3D image (solid_eval = "baked", and texture = "spectral3d", always a
// volume: passes/procedural/solid_volume.h) at binding 5, over the object-space box [-e, e]^3
// (e = solid_bake_extent, mapping.solidNoise.w), and the volume as a height: every stage that
// reads a solid height from it includes this file (the material module, surface_material.glsl;
// displacement's stages, displaced_surface.glsl; the height bakes of normal and the parallax
// family, shaders/common/baked_height_source.glsl), so the volume is read one way everywhere.
// No implicit derivatives here: the vertex, tessellation and compute stages include it too.
#ifndef TEXEL_SOLID_VOLUME_GLSL
#define TEXEL_SOLID_VOLUME_GLSL
#include "material.glsl"
#include "solid_textures.glsl"

layout(set = 0, binding = 5) uniform sampler3D solidTexture;

// The volume's texture coordinate of object-space point p.
vec3 solidVolumeCoord(vec3 p) { return p * (0.5 / mapping.solidNoise.w) + 0.5; }

// The level of detail whose texels are `objectSpacing` object units apart (0 where the samples
// are denser than level 0's texels): where a coarse grid of vertices reads the volume, so it
// does not alias the volume's detail (the volume's heightLod, displaced_surface.glsl).
float solidVolumeLod(float objectSpacing) {
    float texelsPerUnit = float(textureSize(solidTexture, 0).x) * 0.5 / mapping.solidNoise.w;
    return max(0.0, log2(texelsPerUnit * objectSpacing));
}

// The volume as a height h at object point p, read at level `lod`, and dh/dp: the volume has no
// formula to differentiate (texture spectral3d is an inverse FFT's output), so h is its
// trilinear value and dh/dp is by central differences one texel of that level apart along each
// axis, at that level (as imageHeightGradient does for a height image), so a minified volume is
// differentiated at the scale it is seen. Where p +- a texel leaves the box the taps clamp to
// its outer texel centres (a one-sided difference there). vec4(h, dh/dp).
vec4 materialBakedHeight(vec3 p, float lod) {
    vec3 size = vec3(textureSize(solidTexture, 0));
    vec3 lo = 0.5 / size, hi = 1.0 - 0.5 / size;
    float e = mapping.solidNoise.w;
    vec3 s = p / e * 0.5 + 0.5;
    vec3 d = exp2(lod) / size; // one texel of level lod, in s
    float h = textureLod(solidTexture, clamp(s, lo, hi), lod).r;
    vec3 g;
    for (int i = 0; i < 3; ++i) {
        vec3 o = vec3(0.0);
        o[i] = d[i];
        g[i] = textureLod(solidTexture, clamp(s + o, lo, hi), lod).r -
               textureLod(solidTexture, clamp(s - o, lo, hi), lod).r;
    }
    // ds/dp = 1 / (2 e).
    return vec4(h, g / (2.0 * d) / (2.0 * e));
}

// Whether a solid height's kind (MaterialKey's solid: TEXEL_SOLID_*, with the BAKED and GREY
// flags) is a volume to read rather than a function to evaluate.
bool isVolumeHeight(int kind) { return (kind & (TEXEL_SOLID_AT_UV - 1)) == TEXEL_SOLID_BAKED; }

// A solid height's value at object point p (`kind` as isVolumeHeight's, without AT_UV): the
// volume's at level `lod`, or the function's (solidHeight: analytic, no level).
float solidHeightValue(int kind, vec3 p, float lod) {
    if (isVolumeHeight(kind)) return textureLod(solidTexture, solidVolumeCoord(p), lod).r;
    return solidHeight(kind, p).x;
}

#endif
