#version 460
// One radix-2 stage of an inverse FFT of n-point lines of an n x n complex buffer (Stockham's
// autosort form, out of place: the result is in natural order after log2 n stages, no bit
// reversal). Stage p = 1, 2, 4, ..., n/2: butterfly j (0 <= j < n/2) of line `line` takes
// a = x[j], b = x[j + n/2], with k = j mod p and w = e^(+i pi k / p) (the inverse's sign),
//   y[2 (j - k) + k] = a + w b,   y[2 (j - k) + k + p] = a - w b
// (Govindaraju et al. 2008, "High performance discrete Fourier transforms on graphics
// processors", radix 2). Rows: element stride 1, line stride n; columns: 1 and n swapped.
// A volume (n^3, spectral3d) is n slices of n lines (invocation z the slice): along x, strides
// (1, n, n^2); along y, (n, 1, n^2); along z, (n^2, 1, n) (element, line, slice); a 2D field
// has one slice.
layout(local_size_x = 8, local_size_y = 8) in;

layout(push_constant) uniform Stage {
    uint n, p;
    uint elementStride, lineStride, sliceStride;
} stage;

layout(std430, set = 0, binding = 0) readonly buffer Source { vec2 src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Target { vec2 dst[]; };

void main() {
    uint j = gl_GlobalInvocationID.x, line = gl_GlobalInvocationID.y;
    uint n = stage.n, p = stage.p, es = stage.elementStride;
    if (j >= n / 2 || line >= n) return;
    uint base = line * stage.lineStride + gl_GlobalInvocationID.z * stage.sliceStride;
    vec2 a = src[base + j * es], b = src[base + (j + n / 2) * es];
    uint k = j & (p - 1u);
    float angle = 3.14159265358979 * float(k) / float(p);
    vec2 w = vec2(cos(angle), sin(angle));
    b = vec2(b.x * w.x - b.y * w.y, b.x * w.y + b.y * w.x);
    uint o = 2u * (j - k) + k;
    dst[base + o * es] = a + b;
    dst[base + (o + p) * es] = a - b;
}
