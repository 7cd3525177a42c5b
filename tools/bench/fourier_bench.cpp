// texel-bench-fourier: spectral synthesis of a 1024^2 1/f^beta field (passes/procedural/
// spectral_field.h: spectrum, 10 + 10 radix-2 Stockham stages, height image) on lavapipe, by
// GPU timestamps (right for compute work, LAVAPIPE.md), against the bandwidth bound of the
// buffers its passes must read and write (memcpy's read+write bandwidth measured in the same
// run) and the CPU reference's double-precision FFT of the same size (engine/reference/
// fourier_spectrum.h, single-threaded); and the 3D synthesis of a 128^3 volume (texture =
// "spectral3d": 7 + 7 + 7 stages) against its own bound. TEXEL_BENCH_PASSES=1 prints every
// pass's time.
#include "bench_util.h"
#include "engine/graph/transient_cache.h"
#include "engine/reference/fourier_spectrum.h"
#include "passes/procedural/spectral_field.h"

#include <complex>
#include <memory>

namespace texel::bench {
namespace {

constexpr uint32_t kSize = 1024;

// Bytes moved at least: the spectrum written, each stage's buffer read and written, the last
// buffer read and the RGBA16F image written.
double synthesisBytes() {
    const double buffer = double(kSize) * kSize * 8.0;
    const double stages = 2.0 * 10.0;
    return buffer + stages * 2.0 * buffer + buffer + double(kSize) * kSize * 8.0;
}

constexpr uint32_t kVolume = 128;

// The same for the volume: 3 x 7 stages over n^3 complex texels, an RGBA16F volume written.
double volumeBytes() {
    const double buffer = double(kVolume) * kVolume * kVolume * 8.0;
    return buffer + 21.0 * 2.0 * buffer + buffer + buffer;
}

// Each iteration's GPU time of synthesising `field` into a new RGBA16F image of `desc`'s kind and
// size (STORAGE and SAMPLED), recorded as `key`; one transient cache for every run.
void benchSynthesis(benchmark::State& state, const SpectralField& field, ImageDesc desc,
                    const char* image, const char* key) {
    Device& d = device();
    SpectralFieldSynth synth(d.ctx);
    auto cache = std::make_shared<TransientCache>();
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    auto run = [&] {
        RenderGraph g;
        g.useTransientCache(cache);
        const ImageHandle out = synth.record(g, field, g.createImage(image, desc));
        g.exportImage(out, Access::SampledFragment);
        RunOptions options;
        options.timings = true;
        return totalMs(g.run(d.ctx, d.allocator, options));
    };
    run(); // transients and pipelines warm
    for (auto _ : state)
        record(state, key, run());
}

void BM_SpectralVolume128(benchmark::State& state) {
    ImageDesc desc;
    desc.kind = ImageKind::Image3D;
    desc.width = desc.height = desc.depth = kVolume;
    benchSynthesis(state, SpectralField{kVolume, 2.5, 1, 3}, desc, "bench volume", "gpu3d");
}

void BM_SpectralField1024(benchmark::State& state) {
    ImageDesc desc;
    desc.width = desc.height = kSize;
    benchSynthesis(state, SpectralField{kSize, 2.5, 1}, desc, "bench field", "gpu");
}

void BM_CpuFft1024(benchmark::State& state) {
    std::vector<std::complex<double>> data(size_t(kSize) * kSize, {1.0, 0.5});
    for (auto _ : state) {
        const double ms = cpuMs([&] { ref::fft2d(data, kSize); });
        benchmark::DoNotOptimize(data.data());
        record(state, "cpu", ms);
    }
}

void BM_Memcpy64MiB(benchmark::State& state) {
    memcpyBenchmark(state);
}

BENCHMARK(BM_Memcpy64MiB)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_SpectralField1024)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_CpuFft1024)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SpectralVolume128)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace
} // namespace texel::bench

int main(int argc, char** argv) {
    using namespace texel::bench;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    const double bound = synthesisBytes() / readWriteBytesPerMs();
    std::printf("\n1024^2 spectral synthesis (spectrum, 20 FFT stages, height), medians of this "
                "run:\n");
    std::printf("  memcpy bandwidth (read+write)  %.1f GB/s -> bandwidth bound %.2f ms (%.0f MB "
                "moved)\n",
                readWriteBytesPerMs() / 1e6, bound, synthesisBytes() / 1e6);
    std::printf("  GPU synthesis   %8.2f ms = %5.2fx bound\n", median("gpu"),
                median("gpu") / bound);
    std::printf("  CPU 2D FFT (double, one thread, FFT only) %8.2f ms = %5.2fx the GPU synthesis\n",
                median("cpu"), median("cpu") / median("gpu"));
    const double volumeBound = volumeBytes() / readWriteBytesPerMs();
    std::printf("128^3 spectral volume (spectrum, 21 FFT stages, volume): bound %.2f ms (%.0f MB "
                "moved); GPU %8.2f ms = %5.2fx bound, %.2fx the 1024^2 field's time\n",
                volumeBound, volumeBytes() / 1e6, median("gpu3d"), median("gpu3d") / volumeBound,
                median("gpu3d") / median("gpu"));
    return 0;
}
