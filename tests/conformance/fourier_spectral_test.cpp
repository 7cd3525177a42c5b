// Spectral synthesis of a 1/f^beta field by inverse FFT on lavapipe (passes/procedural/
// spectral_field.h). Two checks against CPU code of its own (engine/reference/
// fourier_spectrum.h, double): the read-back field's radially averaged power spectrum follows
// 1/f^beta (the fitted log-log slope is -beta within a stated tolerance, for two betas), and the
// field equals a CPU synthesis of the same spectrum (the same documented amplitudes and hashed
// phases, inverted by the CPU's own FFT), which checks the GPU's FFT itself texel by texel.
#include "engine/core/error.h"
#include "engine/io/color.h"
#include "engine/reference/fourier_spectrum.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "passes/procedural/spectral_field.h"
#include "passes/technique.h"
#include "tests/conformance/spectral_readback.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

namespace texel::test {
namespace {

class FourierSpectral : public GpuTest {};

// spectral_spectrum.comp.glsl's hash and phases, from its comment: phi(k) = 2 pi h / 2^32 with
// h = hash(k.y n + k.x + hash(seed * 0x9e3779b9 + 1)), Wellons' lowbias32.
uint32_t lowbias32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// The field as the CPU makes it: 0.5 + Re(inverse DFT of |f|^(-beta/2) e^(i phi)) / (6 sigma),
// clamped to [0, 1].
std::vector<double> cpuField(const SpectralField& f) {
    const size_t n = f.size;
    std::vector<std::complex<double>> spectrum(n * n);
    const uint32_t seedHash = lowbias32(f.seed * 0x9e3779b9u + 1u);
    double power = 0.0;
    for (size_t y = 0; y < n; ++y)
        for (size_t x = 0; x < n; ++x) {
            const double fx = x >= n / 2 ? double(x) - double(n) : double(x);
            const double fy = y >= n / 2 ? double(y) - double(n) : double(y);
            const double f2 = fx * fx + fy * fy;
            if (f2 == 0.0) continue;
            const double a = std::pow(f2, -0.25 * f.beta);
            const uint32_t h = lowbias32(uint32_t(y * n + x) + seedHash);
            const double phase = 2.0 * std::numbers::pi * double(h) / 4294967296.0;
            // The inverse transform as the conjugate of the forward one of the conjugate.
            spectrum[y * n + x] = std::conj(std::polar(a, phase));
            power += a * a;
        }
    ref::fft2d(spectrum, n);
    const double scale = 1.0 / (6.0 * std::sqrt(power / 2.0));
    std::vector<double> field(n * n);
    for (size_t i = 0; i < field.size(); ++i)
        field[i] = std::clamp(0.5 + scale * spectrum[i].real(), 0.0, 1.0); // Re conj = Re
    return field;
}

// The spectrum's scatter: each mode's power is |F|^2 (1 + cos theta) / 2 (the real part mixes
// k and -k with random phases), averaged over a ring of ~2 pi r modes; the fit over r in
// [4, n/4] of 256^2 averages that to a slope error of a few hundredths. Tolerance 0.1.
TEST_F(FourierSpectral, PowerSpectrumFollowsOneOverFToTheBeta) {
    for (double beta : {2.0, 3.0}) {
        const SpectralField f{256, beta, 7};
        std::vector<double> field = synthesizeField(ctx(), allocator(), f);
        double mean = 0;
        for (double v : field)
            mean += v / double(field.size());
        for (double& v : field)
            v -= mean;
        const std::vector<double> power = ref::radialPowerSpectrum(field, f.size);
        const double slope = ref::logLogSlope(power, 4, f.size / 4);
        std::printf("[ measured ] spectral field 256^2, beta %.1f: fitted log-log slope of the "
                    "radially averaged power over f in [4, 64] = %.3f (want %.1f, |error| %.3f)\n",
                    beta, slope, -beta, std::abs(slope + beta));
        EXPECT_NEAR(slope, -beta, 0.1) << "beta " << beta;
    }
}

// The RGBA16F image rounds h in [0, 1] to 2^-11 relative (<= 2.5e-4 near 1/2..1); the GPU's
// float32 FFT of 2 log2 n stages errs by ~1e-6 relative to the field's spread. Tolerance 1e-3.
TEST_F(FourierSpectral, FieldEqualsCpuSynthesisOfTheSameSpectrum) {
    const SpectralField f{128, 2.5, 3};
    const std::vector<double> gpu = synthesizeField(ctx(), allocator(), f), cpu = cpuField(f);
    double worst = 0, sum = 0, lo = 1, hi = 0;
    size_t clamped = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
        const double d = std::abs(gpu[i] - cpu[i]);
        worst = std::max(worst, d), sum += d;
        lo = std::min(lo, cpu[i]), hi = std::max(hi, cpu[i]);
        clamped += cpu[i] == 0.0 || cpu[i] == 1.0;
    }
    std::printf("[ measured ] spectral field 128^2, beta 2.5: GPU vs CPU synthesis max |error| "
                "%.2e, mean %.2e (the field spans [%.3f, %.3f], %.2f %% of texels clamped)\n",
                worst, sum / double(gpu.size()), lo, hi,
                100.0 * double(clamped) / double(gpu.size()));
    EXPECT_LT(worst, 1e-3);
    EXPECT_GT(hi - lo, 0.3); // a field, not a constant
}

// beta outside [0, 5] and a size that is not a power of two are one error line naming the key.
TEST_F(FourierSpectral, BadParametersNameTheKey) {
    auto errorOf = [](const std::string& extra) -> std::string {
        const std::string text = "[[mesh]]\nshape = \"plane\"\n[mesh.material]\ntexture = "
                                 "\"spectral\"\n" +
                                 extra;
        try {
            Scene scene = loadSceneText(text, "spectral", ".");
            checkTechniques(scene);
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    };
    EXPECT_EQ(errorOf(""), "");
    for (const char* extra : {"spectral_beta = 5.5\n", "spectral_beta = -1.0\n"})
        EXPECT_NE(errorOf(extra).find("'mesh.0.material.spectral_beta' must be between 0 and 5"),
                  std::string::npos)
            << errorOf(extra);
    EXPECT_NE(errorOf("spectral_size = 100\n")
                  .find("'mesh.0.material.spectral_size' must be a "
                        "power of two"),
              std::string::npos);
    EXPECT_NE(errorOf("solid_frequency = 3.0\n")
                  .find("'mesh.0.material.solid_frequency' does "
                        "nothing here"),
              std::string::npos);
}

} // namespace
} // namespace texel::test
