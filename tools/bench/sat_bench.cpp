// texel-bench-sat: summed-area tables of 4096^2 8-bit images (1 and 4 channels, uint32) and of
// float32 images (R32F, RGBA32F: float32 minus the mean) by the compute passes (passes/sat)
// against a plain single-threaded -O2 CPU scan and the bandwidth bound: source bytes read +
// table bytes written / memcpy read+write bandwidth of the same run. GPU times are sums of
// per-pass timestamps (right for compute work on lavapipe). Scratch buffers are reused between
// runs (a TransientCache, as the frame renderer keeps) except in the "cold transients" row. The
// "32-bit accesses" row forces the strip shaders' fallback (SatGenerator::set32BitAccessOnly).
#include "bench_util.h"
#include "engine/graph/transient_cache.h"
#include "passes/mipgen/mip_io.h"
#include "passes/sat/sat_generator.h"

#include <deque>
#include <random>

namespace texel::bench {
namespace {

constexpr uint32_t kSize = 4096;

struct SatSource {
    Image image;
    ImageData data;
    Buffer table, mean;
};

// An 8-bit (R8 / RGBA8: uint32 table) or float (R32F / RGBA32F: mean-subtracted float32 table)
// source. strips = true: the source has TRANSFER_SRC usage, so SatGenerator takes its fast
// strip path for 8-bit formats; false: the row + column scans (the path float sources take).
SatSource& source(VkFormat format, bool strips = true) {
    static std::map<std::pair<VkFormat, bool>, SatSource> sources;
    auto it = sources.find({format, strips});
    if (it != sources.end()) return it->second;
    Device& d = device();
    SatSource& s = sources[{format, strips}];
    ImageDesc desc;
    desc.format = format;
    desc.width = desc.height = kSize;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 (strips ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    s.image = Image(d.allocator, desc, "bench sat source");
    const SatLayout layout = satLayout(desc);
    std::mt19937 rng(3);
    if (layout.integer) {
        s.data = ImageData::make(kSize, kSize, layout.channels, PixelType::U8, ColorSpace::Linear);
        for (std::byte& b : s.data.bytes)
            b = std::byte(rng());
    } else {
        s.data = ImageData::make(kSize, kSize, layout.channels, PixelType::F32, ColorSpace::Linear);
        std::uniform_real_distribution<float> value(0.5f, 1.5f);
        for (size_t i = 0; i < size_t(kSize) * kSize * layout.channels; ++i)
            s.data.data<float>()[i] = value(rng);
    }
    s.table = Buffer(d.allocator, layout.bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     MemoryUsage::DeviceLocal, "bench sat table");
    s.mean = Buffer(d.allocator, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                    "bench sat mean");
    RenderGraph g;
    std::deque<Buffer> staging;
    ImageHandle h = g.importImage("bench sat source", external(s.image));
    h = uploadLevel0(g, d.allocator, staging, h, s.image.desc(), s.data);
    g.exportImage(h, Access::SampledFragment);
    g.run(d.ctx, d.allocator);
    return s;
}

VkFormat formatOf(uint32_t channels, bool floats = false) {
    if (floats) return channels == 1 ? VK_FORMAT_R32_SFLOAT : VK_FORMAT_R32G32B32A32_SFLOAT;
    return channels == 1 ? VK_FORMAT_R8_UNORM : VK_FORMAT_R8G8B8A8_UNORM;
}

// One SAT in a new graph. `transients`: a TransientCache kept across runs, as the frame
// renderer keeps one, so scratch buffers are reused (warm); null: the graph allocates them
// afresh every run, and each run pays the page faults of first touching them (lavapipe's device
// memory is host memory; allocations over half a 64 MB block get their own vkAllocateMemory).
double satGpuMs(SatGenerator& sat, VkFormat format, bool strips,
                const std::shared_ptr<TransientCache>& transients) {
    Device& d = device();
    SatSource& s = source(format, strips);
    RenderGraph g;
    if (transients) g.useTransientCache(transients);
    ImageHandle h = g.importImage("bench sat source", external(s.image),
                                  ImageState::after(Access::SampledFragment));
    BufferHandle t = g.importBuffer("bench sat table", s.table.handle(), s.table.size());
    BufferHandle m = g.importBuffer("bench sat mean", s.mean.handle(), s.mean.size());
    const auto out = sat.record(g, h, s.image.desc(), t, m);
    g.exportBuffer(out.table, Access::StorageBufferReadGraphics);
    if (out.mean.valid()) g.exportBuffer(out.mean, Access::StorageBufferReadGraphics);
    RunOptions options;
    options.timings = true;
    const auto timings = g.run(d.ctx, d.allocator, options);
    return totalMs(timings); // prints each pass with TEXEL_BENCH_PASSES set
}

// key: the row of the ratio table; strips / warm / floats pick the path and the transients.
void runSat(benchmark::State& state, const std::string& key, bool strips, bool warm,
            bool floats = false, bool access32Only = false) {
    const uint32_t channels = uint32_t(state.range(0));
    const VkFormat format = formatOf(channels, floats);
    SatGenerator sat(device().ctx);
    sat.set32BitAccessOnly(access32Only);
    auto transients = warm ? std::make_shared<TransientCache>() : nullptr;
    satGpuMs(sat, format, strips, transients); // warm-up: pipelines, and the cache if any
    for (auto _ : state)
        record(state, key + " x" + std::to_string(channels),
               satGpuMs(sat, format, strips, transients));
}

void BM_SatCompute(benchmark::State& state) {
    runSat(state, "compute", true, true);
}
void BM_SatComputeAccess32(benchmark::State& state) {
    runSat(state, "compute 32-bit", true, true, false, true);
}
void BM_SatComputeColdTransients(benchmark::State& state) {
    runSat(state, "compute cold", true, false);
}
void BM_SatComputeScans(benchmark::State& state) {
    runSat(state, "scans", false, true);
}
void BM_SatFloat(benchmark::State& state) {
    runSat(state, "float", false, true, true);
}

// Plain CPU scan: running row sum plus the row above.
void BM_SatCpu(benchmark::State& state) {
    const uint32_t c = uint32_t(state.range(0));
    const uint8_t* src = reinterpret_cast<const uint8_t*>(source(formatOf(c)).data.bytes.data());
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
BENCHMARK(BM_SatComputeAccess32)
    ->Arg(1)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK(BM_SatComputeColdTransients)
    ->Arg(1)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK(BM_SatComputeScans)
    ->Arg(1)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_SatFloat)
    ->Arg(1)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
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
    auto ratio = [](const std::string& key, double bound) {
        char text[64];
        std::snprintf(text, sizeof text, "%.2f ms = %.2fx bound", median(key), median(key) / bound);
        return std::string(text);
    };
    for (uint32_t c : {1u, 4u}) {
        const double bytes = double(kSize) * kSize * c * (1 + 4); // read 8-bit, write uint32
        const double bound = bytes / readWriteBytesPerMs();
        const std::string k = " x" + std::to_string(c);
        std::printf("  %u channel(s): bound %.2f ms | strips %s | strips, 32-bit accesses %s | "
                    "strips, cold transients %s | row+column scans %s | cpu %s\n",
                    c, bound, ratio("compute" + k, bound).c_str(),
                    ratio("compute 32-bit" + k, bound).c_str(),
                    ratio("compute cold" + k, bound).c_str(), ratio("scans" + k, bound).c_str(),
                    ratio("cpu" + k, bound).c_str());
    }
    for (uint32_t c : {1u, 4u}) {
        const double bytes = double(kSize) * kSize * c * (4 + 4); // read float32, write float32
        const double bound = bytes / readWriteBytesPerMs();
        std::printf("  float32 x%u (R32F / RGBA32F, mean subtracted): bound %.2f ms | scans %s\n",
                    c, bound, ratio("float x" + std::to_string(c), bound).c_str());
    }
    return 0;
}
