#version 460
#extension GL_GOOGLE_include_directive : require
// solid_eval = "baked": the solid texture evaluated once at the centre of every texel of a 3D
// image covering the object-space box [-solid_bake_extent, +solid_bake_extent]^3, with the very
// code the fragment shaders run per fragment (solid_textures.glsl); the material module then
// samples it trilinearly (surface_material.glsl, TEXEL_SOLID_BAKED). passes/procedural/
// solid_volume.h records it in GpuScene's upload. Built per volume format (VOLUME_FORMAT: rgba16f
// for the coloured kinds, r16f for the grey ones, whose one channel holds the same halves: the
// volume is a quarter of the bytes; rgba8 and r8 for solid_precision = "byte").
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(constant_id = 0) const int SOLID_KIND = 1; // TEXEL_SOLID_*

// The material's Mapping uniform (material.glsl, binding 2), the block the fragment shaders
// read: the solid part (frame, noise, wood with its grain and colours, marble) outgrew the 128
// bytes of push constants every device has.
#include "../common/solid_textures.glsl"

layout(set = 0, binding = 0, VOLUME_FORMAT) uniform writeonly image3D volume;

void main() {
    ivec3 size = imageSize(volume);
    ivec3 i = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(i, size))) return;
    vec3 p = ((vec3(i) + 0.5) / vec3(size) * 2.0 - 1.0) * mapping.solidNoise.w;
    imageStore(volume, i, vec4(solidTextureColor(SOLID_KIND, p), 1.0));
}
