#version 460
#extension GL_GOOGLE_include_directive : require
// Spectral synthesis, last step: the inverse FFT's real part as a grey height image
// (spectral_output.inc: h = clamp(0.5 + scale z, 0, 1), scale = 1 / (6 sigma)).
layout(local_size_x = 8, local_size_y = 8) in;

#include "spectral_output.inc"

layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D heightImage;

void main() {
    uvec2 x = gl_GlobalInvocationID.xy;
    if (x.x >= params.n || x.y >= params.n) return;
    float h = spectralHeight(x.y * params.n + x.x);
    imageStore(heightImage, ivec2(x), vec4(h, h, h, 1.0));
}
