#version 460
#extension GL_GOOGLE_include_directive : require
// height = "solid" for a technique that reads its height over uv (normal, the parallax family):
// the material's solid texture as a height, h(s) = solidHeight(kind, (s, 0)), the very function
// the fragment shaders run (solid_textures.glsl, with the material's Mapping uniform), at the
// centre of every texel of one tile of s, s in [0, 1)^2. passes/procedural/procedural_height.h
// records it in GpuScene's upload; its mip chain follows by passes/mipgen. VOLUME (a variant:
// 0 or 1): texture spectral3d, read from its volume at binding 5 instead, at level 0
// (solid_volume.glsl).
layout(local_size_x = 8, local_size_y = 8) in;

layout(constant_id = 0) const int SOLID_KIND = 1; // TEXEL_SOLID_* (a function of the point)

layout(push_constant) uniform BakeSize {
    ivec2 size;
} bake;

#include "../common/baked_height_source.glsl"

layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D heightImage;

void main() {
    ivec2 i = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(i, bake.size))) return;
    vec2 s = (vec2(i) + 0.5) / vec2(bake.size);
    float h = bakedHeightAt(vec3(s, 0.0));
    imageStore(heightImage, i, vec4(h, h, h, 1.0));
}
