#version 460
#extension GL_GOOGLE_include_directive : require
// Spectral synthesis in 3D (texture = "spectral3d"), last step: the inverse 3D FFT's real part
// as a grey volume (spectral_output.inc: h = clamp(0.5 + scale z, 0, 1), scale = 1 / (6 sigma)),
// into level 0 of the solid texture's one-channel 3D image (VOLUME_FORMAT: r16f, or r8 for
// solid_precision = "byte").
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

#include "spectral_output.inc"

layout(set = 0, binding = 1, VOLUME_FORMAT) uniform writeonly image3D volume;

void main() {
    uvec3 x = gl_GlobalInvocationID.xyz;
    uint n = params.n;
    if (any(greaterThanEqual(x, uvec3(n)))) return;
    float h = spectralHeight((x.z * n + x.y) * n + x.x);
    imageStore(volume, ivec3(x), vec4(h, h, h, 1.0));
}
