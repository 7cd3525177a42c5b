// sRGB transfer functions (IEC 61966-2-1) for compute shaders that read and write 8-bit sRGB
// codes through UNORM views, without pow() or a table — both were slow on lavapipe: llvmpipe
// turns a dynamically indexed constant array into a 256-way branch ladder (it never finished
// compiling), a table in a storage buffer costs a scalar gather per lane, and pow() is
// exp2(log2()) per channel. Instead: short polynomial fits (Horner, monomial coefficients),
// branch-free (the linear toe by a select), fitted by weighted minimax (Lawson) so that the
// error is measured where it matters — in 8-bit code units after re-encoding.

// Decode of an 8-bit code c = k/255: c <= 0.04045 -> c / 12.92, else ((c + 0.055) / 1.055)^2.4
// by one degree-5 polynomial in c, fitted on the codes 11..255: max error 0.012 LSB once
// re-encoded (relative 1.1e-3; dark codes weigh more since the encode is steep there).
vec3 srgbToLinear(vec3 c) {
    vec3 h = 0.08559240790946382 * c - 0.30329676725007826;
    h = h * c + 0.6636933887360967;
    h = h * c + 0.5206199990042294;
    h = h * c + 0.03257138019930491;
    h = h * c + 0.0009242414465235055;
    return mix(h, c * (1.0 / 12.92), lessThanEqual(c, vec3(0.04045)));
}

// Encode of linear l in [0, 1]: l <= 0.0031308 -> 12.92 l, else 1.055 l^(1/2.4) - 0.055 by one
// sqrt and a degree-7 polynomial in s = sqrt(l) on [0.0560, 1]: max error 0.018 LSB (the
// encode before it took three sqrts per channel for 3e-4 LSB; far below what 8 bits can show).
vec3 linearToSrgb(vec3 l) {
    vec3 s = sqrt(l);
    vec3 h = 1.8435384310019476 * s - 7.555795285646494;
    h = h * s + 12.840740986506233;
    h = h * s - 11.810191577571752;
    h = h * s + 6.5271928505003265;
    h = h * s - 2.425528485790541;
    h = h * s + 1.6238967102238;
    h = h * s - 0.04378189855741397;
    return mix(h, l * 12.92, lessThanEqual(l, vec3(0.0031308)));
}
