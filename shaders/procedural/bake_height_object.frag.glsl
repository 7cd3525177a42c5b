#version 460
#extension GL_GOOGLE_include_directive : require
// height = "solid" with height_space = "object": the lecture's t(x, y, z) at the object-space
// point of each texel of the mesh's uv square (bake_height_object.vert.glsl), through the very
// function the fragment shaders run (solid_textures.glsl with the material's Mapping uniform,
// which moves the point into the solid frame). Alpha 1 marks the texels a triangle covered; the
// dilation that follows (dilate_height.comp.glsl) fills the uncovered ones next to them.
// VOLUME (a variant: 0 or 1): texture spectral3d, read from its volume at binding 5 at level 0.
layout(constant_id = 0) const int SOLID_KIND = 1; // TEXEL_SOLID_* (a function of the point)

#include "../common/baked_height_source.glsl"

layout(location = 0) in vec3 objectPosition;
layout(location = 0) out vec4 height;

void main() {
    float h = bakedHeightAt(objectPosition);
    height = vec4(h, h, h, 1.0);
}
