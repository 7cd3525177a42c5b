// The last step of spectral synthesis, shared by spectral_field (2D) and spectral_volume (3D):
// the inverse FFT's complex field in, the real part z as a grey height h = clamp(0.5 + scale z,
// 0, 1). scale = 1 / (6 sigma) with sigma^2 = sum |F|^2 / 2 the real part's variance (computed
// on the CPU from the same amplitudes), so the field is centred on 1/2 and is clamped only beyond
// 3 sigma (0.27 % of a Gaussian's texels). Binding 1 (the output image) is the includer's.
layout(push_constant) uniform Params {
    uint n; // texels a side
    float scale;
} params;

layout(std430, set = 0, binding = 0) readonly buffer Field { vec2 field[]; };

// h of the field's element i (row-major: x fastest).
float spectralHeight(uint i) {
    return clamp(0.5 + params.scale * field[i].x, 0.0, 1.0);
}
