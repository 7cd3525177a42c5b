// texel-bench-sat: summed-area tables of 4096^2 8-bit images (1 and 4 channels, uint32) by the
// compute passes (passes/sat) against a plain single-threaded -O2 CPU scan and the bandwidth
// bound: source bytes read + table bytes written / memcpy read+write bandwidth of the same run.
// GPU times are sums of per-pass timestamps (right for compute work on lavapipe).
#include "bench_util.h"
#include "passes/mipgen/mip_io.h"
#include "passes/sat/sat_generator.h"

#include <cstdlib>
#include <deque>
#include <random>

namespace texel::bench {
namespace {

constexpr uint32_t kSize = 4096;

struct SatSource {
    Image image;
    ImageData data;
    Buffer table;
};

// strips = true: the source has TRANSFER_SRC usage, so SatGenerator takes its fast strip path;
// false: the row + column scans (the path before, and the one float sources take).
SatSource& source(uint32_t channels, bool strips = true) {
    static std::map<std::pair<uint32_t, bool>, SatSource> sources;
    auto it = sources.find({channels, strips});
    if (it != sources.end()) return it->second;
    Device& d = device();
    SatSource& s = sources[{channels, strips}];
    ImageDesc desc;
    desc.format = channels == 1 ? VK_FORMAT_R8_UNORM : VK_FORMAT_R8G8B8A8_UNORM;
    desc.width = desc.height = kSize;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 (strips ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    s.image = Image(d.allocator, desc, "bench sat source");
    s.data = ImageData::make(kSize, kSize, channels, PixelType::U8, ColorSpace::Linear);
    std::mt19937 rng(3);
    for (std::byte& b : s.data.bytes)
        b = std::byte(rng());
    s.table = Buffer(d.allocator, satLayout(desc).bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     MemoryUsage::DeviceLocal, "bench sat table");
    RenderGraph g;
    std::deque<Buffer> staging;
    ImageHandle h = g.importImage("bench sat source", external(s.image));
    h = uploadLevel0(g, d.allocator, staging, h, s.image.desc(), s.data);
    g.exportImage(h, Access::SampledFragment);
    g.run(d.ctx, d.allocator);
    return s;
}

double satGpuMs(SatGenerator& sat, uint32_t channels, bool strips = true) {
    Device& d = device();
    SatSource& s = source(channels, strips);
    RenderGraph g;
    ImageHandle h = g.importImage("bench sat source", external(s.image),
                                  ImageState::after(Access::SampledFragment));
    BufferHandle t = g.importBuffer("bench sat table", s.table.handle(), s.table.size());
    const auto out = sat.record(g, h, s.image.desc(), t);
    g.exportBuffer(out.table, Access::StorageBufferReadGraphics);
    RunOptions options;
    options.timings = true;
    const auto timings = g.run(d.ctx, d.allocator, options);
    if (std::getenv("TEXEL_BENCH_PASSES")) // per-pass GPU times, for finding the slow one
        for (const PassTiming& t : timings)
            std::printf("    %-40s %8.2f ms\n", t.name.c_str(), t.ms);
    return totalMs(timings);
}

void BM_SatCompute(benchmark::State& state) {
    const uint32_t channels = uint32_t(state.range(0));
    SatGenerator sat(device().ctx);
    satGpuMs(sat, channels); // warm-up
    for (auto _ : state)
        record(state, "compute x" + std::to_string(channels), satGpuMs(sat, channels));
}

void BM_SatComputeScans(benchmark::State& state) {
    const uint32_t channels = uint32_t(state.range(0));
    SatGenerator sat(device().ctx);
    satGpuMs(sat, channels, false);
    for (auto _ : state)
        record(state, "scans x" + std::to_string(channels), satGpuMs(sat, channels, false));
}

// Plain CPU scan: running row sum plus the row above.
void BM_SatCpu(benchmark::State& state) {
    const uint32_t c = uint32_t(state.range(0));
    const uint8_t* src = reinterpret_cast<const uint8_t*>(source(c).data.bytes.data());
    std::vector<uint32_t> sat(size_t(kSize) * kSize * c);
    for (auto _ : state) {
        const double ms = cpuMs([&] {
            for (uint32_t y = 0; y < kSize; ++y) {
                uint32_t row[4] = {0, 0, 0, 0};
                const size_t base = size_t(y) * kSize * c;
                for (uint32_t x = 0; x < kSize; ++x)
                    for (uint32_t k = 0; k < c; ++k) {
                        const size_t i = base + size_t(x) * c + k;
                        row[k] += src[i];
                        sat[i] = row[k] + (y ? sat[i - size_t(kSize) * c] : 0u);
                    }
            }
        });
        benchmark::DoNotOptimize(sat.data());
        record(state, "cpu x" + std::to_string(c), ms);
    }
}

void BM_Memcpy64MiB(benchmark::State& state) {
    memcpyBenchmark(state);
}

BENCHMARK(BM_Memcpy64MiB)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_SatCompute)
    ->Arg(1)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK(BM_SatComputeScans)
    ->Arg(1)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_SatCpu)->Arg(1)->Arg(4)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

} // namespace
} // namespace texel::bench

int main(int argc, char** argv) {
    using namespace texel::bench;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::printf(
        "\n4096^2 summed-area tables (uint32), medians of this run; memcpy read+write %.1f GB/s\n",
        readWriteBytesPerMs() / 1e6);
    for (uint32_t c : {1u, 4u}) {
        const double bytes = double(kSize) * kSize * c * (1 + 4); // read 8-bit, write uint32
        const double bound = bytes / readWriteBytesPerMs();
        const std::string k = std::to_string(c);
        std::printf(
            "  %u channel(s): bound %.2f ms | compute (strips) %.2f ms = %.2fx bound | "
            "compute (row+column scans) %.2f ms = %.2fx bound | cpu %.2f ms = %.2fx bound\n",
            c, bound, median("compute x" + k), median("compute x" + k) / bound,
            median("scans x" + k), median("scans x" + k) / bound, median("cpu x" + k),
            median("cpu x" + k) / bound);
    }
    return 0;
}
