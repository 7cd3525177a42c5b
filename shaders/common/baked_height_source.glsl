// What a solid height baked over uv is read from (shaders/procedural/bake_height.comp.glsl and
// bake_height_object.frag.glsl, passes/procedural/procedural_height.h), by the VOLUME variant:
// 0, the material's solid texture as a function of the point (solidHeight with the includer's
// SOLID_KIND, the fragment shaders' own function); 1, texture spectral3d's volume (binding 5,
// its trilinear value at level 0, solid_volume.glsl). Only the volume variant declares binding
// 5, so the function bakes need no volume bound.
#ifndef TEXEL_BAKED_HEIGHT_SOURCE_GLSL
#define TEXEL_BAKED_HEIGHT_SOURCE_GLSL
#if VOLUME
#include "solid_volume.glsl"
#else
#include "solid_textures.glsl"
#endif

// h at object-space point p.
float bakedHeightAt(vec3 p) {
#if VOLUME
    return solidHeightValue(TEXEL_SOLID_BAKED, p, 0.0);
#else
    return solidHeight(SOLID_KIND, p).x;
#endif
}

#endif
