// texel-bench-mip: the full mip chain of a 4096^2 RGBA8 sRGB image — the compute pass
// (passes/mipgen, box filter), the vkCmdBlitImage chain, a plain single-threaded -O2 CPU loop —
// against the bandwidth bound: bytes read + written by the chain / memcpy read+write bandwidth
// measured in the same run. GPU times are sums of per-pass timestamps (right for compute and
// transfer work on lavapipe, LAVAPIPE.md). Prints the ratio table after the benchmarks.
#include "bench_util.h"
#include "engine/graph/transient_cache.h"
#include "engine/io/color.h"
#include "passes/mipgen/mip_generator.h"
#include "passes/mipgen/mip_io.h"

#include <cmath>
#include <deque>
#include <memory>
#include <random>

namespace texel::bench {
namespace {

constexpr uint32_t kSize = 4096;

struct MipTarget {
    Image image;
    ImageDesc desc;
    ImageData level0;
};

// One image with level 0 uploaded; every benchmark regenerates levels 1..12 in place.
MipTarget& target() {
    static MipTarget t = [] {
        MipTarget m;
        Device& d = device();
        ImageDesc desc;
        desc.format = VK_FORMAT_R8G8B8A8_SRGB;
        desc.width = desc.height = kSize;
        desc.mipLevels = 0;
        desc.mutableFormat = true;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        m.image = Image(d.allocator, desc, "bench mip target");
        m.desc = m.image.desc();
        m.level0 = ImageData::make(kSize, kSize, 4, PixelType::U8, ColorSpace::SRGB);
        std::mt19937 rng(1);
        for (std::byte& b : m.level0.bytes)
            b = std::byte(rng());
        RenderGraph g;
        std::deque<Buffer> staging;
        ImageHandle h = g.importImage("bench mip target", external(m.image));
        h = uploadLevel0(g, d.allocator, staging, h, m.desc, m.level0);
        g.exportImage(h, Access::SampledFragment);
        g.run(d.ctx, d.allocator);
        return m;
    }();
    return t;
}

// Bytes the chain must read (levels 0..n-2) and write (levels 1..n-1) at least.
double chainBytes() {
    double bytes = 0;
    for (uint32_t m = 0; m + 1 < target().desc.mipLevels; ++m) {
        const double w = mipSize(kSize, m), h = w;
        const double w1 = mipSize(kSize, m + 1), h1 = w1;
        bytes += 4 * (w * h + w1 * h1);
    }
    return bytes;
}

// GPU time (timestamps) of one chain, and the CPU time the process spent on it: lavapipe runs the
// "GPU" on the CPU's threads, so the CPU time is the work done, which another process loading
// the machine hardly changes (the GPU time then grows with the wait for a core).
struct ChainTime {
    double gpuMs, cpuMs;
};

template <class Record> ChainTime runChain(Record&& recordChain) {
    Device& d = device();
    MipTarget& t = target();
    // Transients (e.g. a staging copy of level 0) stay allocated across runs, as in a renderer.
    static auto transients = std::make_shared<TransientCache>();
    RenderGraph g;
    g.useTransientCache(transients);
    ImageHandle h = g.importImage("bench mip target", external(t.image),
                                  ImageState::after(Access::SampledFragment));
    h = recordChain(g, h);
    g.exportImage(h, Access::SampledFragment);
    RunOptions options;
    options.timings = true;
    const double cpu0 = processCpuMs();
    const double gpu = totalMs(g.run(d.ctx, d.allocator, options));
    return {gpu, processCpuMs() - cpu0};
}

void recordChain(benchmark::State& state, const std::string& key, ChainTime t) {
    record(state, key, t.gpuMs);
    samples()[key + " cpu"].push_back(t.cpuMs);
}

void BM_MipComputeBox(benchmark::State& state) {
    MipGenerator mips(device().ctx);
    auto chain = [&](RenderGraph& g, ImageHandle h) {
        return mips.record(g, h, target().desc, MipFilter::Box, "bench");
    };
    runChain(chain); // warm-up: llvmpipe compiles shader variants on first use
    for (auto _ : state)
        recordChain(state, "compute", runChain(chain));
}

// The same chain with one dispatch per level (the fallback path for sizes that are not
// multiples of 8).
void BM_MipComputeBoxPerLevel(benchmark::State& state) {
    MipGenerator mips(device().ctx);
    mips.setPerLevelOnly(true);
    auto chain = [&](RenderGraph& g, ImageHandle h) {
        return mips.record(g, h, target().desc, MipFilter::Box, "bench");
    };
    runChain(chain);
    for (auto _ : state)
        recordChain(state, "compute per level", runChain(chain));
}

// The same chain of the same bytes read as linear RGBA8 UNORM: no sRGB decode / encode.
void BM_MipComputeBoxUnorm(benchmark::State& state) {
    MipGenerator mips(device().ctx);
    ImageDesc desc = target().desc;
    desc.format =
        VK_FORMAT_R8G8B8A8_UNORM; // the image is mutable; the pass uses UNORM views anyway
    auto chain = [&](RenderGraph& g, ImageHandle h) {
        return mips.record(g, h, desc, MipFilter::Box, "bench");
    };
    runChain(chain);
    for (auto _ : state)
        recordChain(state, "compute unorm", runChain(chain));
}

void BM_MipComputeLanczos(benchmark::State& state) {
    MipGenerator mips(device().ctx);
    auto chain = [&](RenderGraph& g, ImageHandle h) {
        return mips.record(g, h, target().desc, MipFilter::Lanczos, "bench");
    };
    runChain(chain);
    for (auto _ : state)
        recordChain(state, "compute lanczos", runChain(chain));
}

void BM_MipBlitChain(benchmark::State& state) {
    auto chain = [&](RenderGraph& g, ImageHandle h) {
        return recordBlitChain(g, h, target().desc);
    };
    runChain(chain);
    for (auto _ : state)
        recordChain(state, "blit", runChain(chain));
}

// The plain CPU loop: decode by table, 2x2 average in float, encode with linearToSrgb (exact).
void BM_MipCpuLoop(benchmark::State& state) {
    float decode[256];
    for (int i = 0; i < 256; ++i)
        decode[i] = srgbToLinear(i / 255.0f);
    const ImageData& src = target().level0;
    for (auto _ : state) {
        std::vector<uint8_t> prev(reinterpret_cast<const uint8_t*>(src.bytes.data()),
                                  reinterpret_cast<const uint8_t*>(src.bytes.data()) +
                                      src.byteSize());
        const double ms = cpuMs([&] {
            for (uint32_t n = kSize; n > 1; n /= 2) {
                const uint32_t m = n / 2;
                std::vector<uint8_t> next(size_t(m) * m * 4);
                for (uint32_t y = 0; y < m; ++y)
                    for (uint32_t x = 0; x < m; ++x)
                        for (uint32_t c = 0; c < 4; ++c) {
                            auto at = [&](uint32_t xx, uint32_t yy) {
                                return prev[(size_t(yy) * n + xx) * 4 + c];
                            };
                            const uint8_t a = at(2 * x, 2 * y), b = at(2 * x + 1, 2 * y),
                                          e = at(2 * x, 2 * y + 1), f = at(2 * x + 1, 2 * y + 1);
                            float v;
                            if (c < 3)
                                v = linearToSrgb(0.25f *
                                                 (decode[a] + decode[b] + decode[e] + decode[f]));
                            else
                                v = (a + b + e + f) / (4.0f * 255.0f);
                            next[(size_t(y) * m + x) * 4 + c] =
                                uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
                        }
                prev.swap(next);
            }
        });
        benchmark::DoNotOptimize(prev.data());
        record(state, "cpu", ms);
    }
}

void BM_Memcpy64MiB(benchmark::State& state) {
    memcpyBenchmark(state);
}

BENCHMARK(BM_Memcpy64MiB)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_MipComputeBox)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_MipComputeBoxPerLevel)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_MipComputeBoxUnorm)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_MipBlitChain)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_MipComputeLanczos)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_MipCpuLoop)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace
} // namespace texel::bench

int main(int argc, char** argv) {
    using namespace texel::bench;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    const double bound = chainBytes() / readWriteBytesPerMs();
    std::printf("\n4096^2 RGBA8 sRGB mip chain (13 levels), medians of this run:\n");
    std::printf(
        "  memcpy bandwidth (read+write)  %.1f GB/s -> bandwidth bound %.2f ms (%.1f MB moved)\n",
        readWriteBytesPerMs() / 1e6, bound, chainBytes() / 1e6);
    const double blit = median("blit"), blitCpu = median("blit cpu");
    for (const std::string k :
         {"compute", "compute per level", "compute unorm", "blit", "compute lanczos", "cpu"}) {
        if (median(k) <= 0) continue;
        std::printf("  %-18s %8.2f ms  = %5.2fx bound  = %5.2fx blit", k.c_str(), median(k),
                    median(k) / bound, blit > 0 ? median(k) / blit : 0.0);
        if (median(k + " cpu") > 0)
            std::printf("   | CPU time %7.2f ms = %5.2fx blit's", median(k + " cpu"),
                        blitCpu > 0 ? median(k + " cpu") / blitCpu : 0.0);
        std::printf("\n");
    }
    return 0;
}
