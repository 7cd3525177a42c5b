#pragma once
// CPU tools to check a synthesized 1/f^beta field (passes/procedural/spectral_field.h): a 2D
// discrete Fourier transform in double (iterative radix-2 Cooley-Tukey with bit reversal, a
// different algorithm from the GPU's Stockham stages), the radially averaged power spectrum, and
// the least-squares slope of log power against log frequency.
#include <complex>
#include <vector>

namespace texel::ref {

// In place, forward (e^(-2 pi i k x / n)), unnormalized; n x n, n a power of two, row-major.
void fft2d(std::vector<std::complex<double>>& data, size_t n);

// power[r] = the mean |F(k)|^2 over the frequencies k (signed, in cycles per image) with
// round(|k|) = r, r = 0 .. n/2; the field's mean is not removed.
std::vector<double> radialPowerSpectrum(const std::vector<double>& field, size_t n);

// The same in 3D (texture = "spectral3d"): an n^3 field, x fastest then y then z; power[r] over
// the spherical shells round(|k|) = r, r = 0 .. n/2.
void fft3d(std::vector<std::complex<double>>& data, size_t n);
std::vector<double> radialPowerSpectrum3d(const std::vector<double>& field, size_t n);

// The slope of the least-squares line through (log r, log power[r]) for r in [first, last].
double logLogSlope(const std::vector<double>& power, size_t first, size_t last);

} // namespace texel::ref
