#version 460
// Spectral synthesis, last step: the inverse FFT's real part z(x) as a grey height image,
// h = clamp(0.5 + scale z, 0, 1), scale = 1 / (6 sigma) with sigma^2 = sum |F|^2 / 2 the real
// part's variance (computed on the CPU from the same amplitudes), so the field is centred on 1/2
// and is clamped only beyond 3 sigma (0.27 % of a Gaussian's texels).
layout(local_size_x = 8, local_size_y = 8) in;

layout(push_constant) uniform Params {
    uint n;
    float scale;
} params;

layout(std430, set = 0, binding = 0) readonly buffer Field { vec2 field[]; };
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D heightImage;

void main() {
    uvec2 x = gl_GlobalInvocationID.xy;
    if (x.x >= params.n || x.y >= params.n) return;
    float h = clamp(0.5 + params.scale * field[x.y * params.n + x.x].x, 0.0, 1.0);
    imageStore(heightImage, ivec2(x), vec4(h, h, h, 1.0));
}
