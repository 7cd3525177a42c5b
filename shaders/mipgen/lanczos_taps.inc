// Lanczos-windowed sinc, a = 2, stretched by the size ratio s = n / m (a low-pass at the new
// Nyquist rate): destination texel d has its centre at c = (d + 0.5) s in source texels, and source
// texel j (centre j + 0.5) gets the weight L((j + 0.5 - c) / s), normalized to sum 1. Indices
// outside [0, n) clamp to the edge texel. Sharper than the box and less aliased; its negative
// lobes can overshoot (UNORM and sRGB results are clamped).
const float PI = 3.14159265358979;
float lanczos2(float x) {
    x = abs(x);
    if (x < 1e-6) return 1.0;
    if (x >= 2.0) return 0.0;
    float px = PI * x;
    return 2.0 * sin(px) * sin(px * 0.5) / (px * px);
}

// s = n / m <= 3 (n = 3 -> m = 1; otherwise <= 2.5): at most 4 s + 1 = 13 taps.
const int MAX_TAPS = 13;

// The taps of destination index d on one axis of n -> m texels: first source index and weights.
int lanczosTaps(int d, int n, int m, out int first, out float w[MAX_TAPS]) {
    float s = float(n) / float(m), c = (float(d) + 0.5) * s, r = 2.0 * s;
    first = int(ceil(c - r - 0.5));
    int last = int(floor(c + r - 0.5));
    int count = min(last - first + 1, MAX_TAPS);
    float sum = 0.0;
    for (int i = 0; i < MAX_TAPS; ++i) {
        w[i] = i < count ? lanczos2((float(first + i) + 0.5 - c) / s) : 0.0;
        sum += w[i];
    }
    for (int i = 0; i < MAX_TAPS; ++i) w[i] /= sum;
    return count;
}
