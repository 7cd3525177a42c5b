// Per-draw texture-mapping parameters of the forward pass (std140 uniform, set 0 binding 2).
// Must match MappingUniforms in engine/render/frame_data.h.
#ifndef TEXEL_MATERIAL_GLSL
#define TEXEL_MATERIAL_GLSL

// MappingUniforms' kMaxSines (engine/render/frame_data.h).
#define TEXEL_MAX_SINES 16

layout(set = 0, binding = 2, std140) uniform Mapping {
    vec4 toFrame[3]; // rows of the affine object -> projection-frame transform
    // The choices below are specialization constants of the forward shader; it reads them
    // from here only in its UBER (measurement) mode.
    ivec4 mode;      // x mapping, y inverse, z seam, w function texture (TEXEL_FN_*)
    vec4 params;     // x triplanar sharpness
    ivec4 filtering; // x TEXEL_FILTER_* (filters.glsl)
    // Solid textures (solid_textures.glsl): rows of the affine object -> solid-frame transform
    // and their parameters.
    vec4 solidFrame[3];
    ivec4 solidInts;  // x octaves, y seed
    vec4 solidNoise;  // x frequency, y lacunarity, z gain, w bake extent
    vec4 solidWood;   // x rings, y turbulence, z sharpness, w grain
    vec4 solidMarble; // x frequency, y turbulence, z sines offset
    vec4 solidWoodGrain; // xyz the grain noise's frequency per axis
    vec4 solidWoodLight, solidWoodDark; // rgb: linear
    // texture = "sines" (fourier_sines.glsl): term i's frequency (xyz) and phase (w), its
    // amplitude in sinesAmplitude[i / 4][i % 4]; solidInts.z terms.
    vec4 sinesWave[TEXEL_MAX_SINES];
    vec4 sinesAmplitude[TEXEL_MAX_SINES / 4];
} mapping;

vec3 toProjectionFrame(vec3 p) {
    return vec3(dot(mapping.toFrame[0].xyz, p) + mapping.toFrame[0].w,
                dot(mapping.toFrame[1].xyz, p) + mapping.toFrame[1].w,
                dot(mapping.toFrame[2].xyz, p) + mapping.toFrame[2].w);
}
// Directions rotate with the frame only (its scale is uniform).
vec3 toProjectionFrameDirection(vec3 d) {
    return vec3(dot(mapping.toFrame[0].xyz, d), dot(mapping.toFrame[1].xyz, d), dot(mapping.toFrame[2].xyz, d));
}

#endif
