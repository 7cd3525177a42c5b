#include "engine/reference/fourier_spectrum.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace texel::ref {
namespace {

// One line of n points at data[start + i * stride].
void fft1d(std::vector<std::complex<double>>& data, size_t n, size_t start, size_t stride) {
    auto at = [&](size_t i) -> std::complex<double>& { return data[start + i * stride]; };
    for (size_t i = 1, j = 0; i < n; ++i) { // bit-reversal permutation
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) std::swap(at(i), at(j));
    }
    for (size_t len = 2; len <= n; len <<= 1) {
        const double angle = -2.0 * std::numbers::pi / double(len);
        for (size_t i = 0; i < n; i += len)
            for (size_t k = 0; k < len / 2; ++k) {
                const std::complex<double> w = std::polar(1.0, angle * double(k));
                const std::complex<double> a = at(i + k), b = w * at(i + k + len / 2);
                at(i + k) = a + b;
                at(i + k + len / 2) = a - b;
            }
    }
}

// The mean |f|^2 over each integer radius |k| of an n x n x `depth` spectrum (depth 1: a 2D one),
// k's components taken as signed frequencies (index >= n/2 wraps to index - n); radii beyond
// n/2 (the corners outside the inscribed circle or sphere) are left out.
std::vector<double> radialMean(const std::vector<std::complex<double>>& f, size_t n, size_t depth) {
    std::vector<double> sum(n / 2 + 1, 0.0), count(n / 2 + 1, 0.0);
    const long half = long(n / 2);
    auto wrap = [&](size_t i) { return long(i) >= half ? long(i) - long(n) : long(i); };
    for (size_t z = 0; z < depth; ++z)
        for (size_t y = 0; y < n; ++y)
            for (size_t x = 0; x < n; ++x) {
                const long kx = wrap(x), ky = wrap(y), kz = wrap(z);
                const size_t r =
                    size_t(std::lround(std::sqrt(double(kx * kx + ky * ky + kz * kz))));
                if (r > n / 2) continue;
                sum[r] += std::norm(f[(z * n + y) * n + x]);
                count[r] += 1.0;
            }
    for (size_t r = 0; r < sum.size(); ++r)
        sum[r] = count[r] > 0 ? sum[r] / count[r] : 0.0;
    return sum;
}

} // namespace

void fft2d(std::vector<std::complex<double>>& data, size_t n) {
    for (size_t y = 0; y < n; ++y)
        fft1d(data, n, y * n, 1);
    for (size_t x = 0; x < n; ++x)
        fft1d(data, n, x, n);
}

std::vector<double> radialPowerSpectrum(const std::vector<double>& field, size_t n) {
    std::vector<std::complex<double>> f(field.begin(), field.end());
    fft2d(f, n);
    return radialMean(f, n, 1);
}

void fft3d(std::vector<std::complex<double>>& data, size_t n) {
    const size_t n2 = n * n;
    for (size_t z = 0; z < n; ++z)
        for (size_t y = 0; y < n; ++y)
            fft1d(data, n, z * n2 + y * n, 1);
    for (size_t z = 0; z < n; ++z)
        for (size_t x = 0; x < n; ++x)
            fft1d(data, n, z * n2 + x, n);
    for (size_t i = 0; i < n2; ++i)
        fft1d(data, n, i, n2);
}

std::vector<double> radialPowerSpectrum3d(const std::vector<double>& field, size_t n) {
    std::vector<std::complex<double>> f(field.begin(), field.end());
    fft3d(f, n);
    return radialMean(f, n, n);
}

double logLogSlope(const std::vector<double>& power, size_t first, size_t last) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
    for (size_t r = first; r <= last && r < power.size(); ++r) {
        const double x = std::log(double(r)), y = std::log(power[r]);
        sx += x, sy += y, sxx += x * x, sxy += x * y, m += 1;
    }
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

} // namespace texel::ref
