// Summed-area tables on the GPU (passes/sat) against the exact CPU tables (engine/reference/
// sat.h): uint32 tables of 8-bit images must be identical (4096^2 included); float tables
// (mean subtracted) are measured against double-precision sums, next to what a naive float32
// table (no mean subtraction) would give.
#include "engine/core/error.h"
#include "engine/reference/sat.h"
#include "engine/render/upload.h"
#include "passes/mipgen/mip_io.h"
#include "passes/sat/sat_generator.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace texel::test {
namespace {

struct SatRun {
    SatLayout layout;
    std::vector<uint32_t> table; // raw 32-bit words
    float mean[4] = {0, 0, 0, 0};
};

// transferSrc: give the source TRANSFER_SRC usage, which lets 8-bit sources take the fast
// strip path (passes/sat/sat_generator.h); without it they take the row + column scans.
// tableBytes: the table buffer's size if larger than the layout needs (the table may be larger).
// access32Only: the strip shaders' 32-bit fallback even where the device has shaderInt64.
SatRun runSat(Context& ctx, Allocator& alloc, const ImageData& src, VkFormat format,
              bool transferSrc = false, VkDeviceSize tableBytes = 0, bool access32Only = false) {
    ImageDesc desc;
    desc.format = format;
    desc.width = src.width;
    desc.height = src.height;
    desc.mutableFormat = format == VK_FORMAT_R8G8B8A8_SRGB;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 (transferSrc ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    Image image(alloc, desc, "sat source");
    SatRun run;
    run.layout = satLayout(desc, "sat source");
    Buffer table(alloc, std::max(run.layout.bytes, tableBytes), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 MemoryUsage::Readback, "sat table");
    Buffer mean(alloc, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback, "sat mean");

    RenderGraph graph;
    std::deque<Buffer> staging;
    ImageHandle h = graph.importImage("sat source", external(image));
    h = uploadLevel0(graph, alloc, staging, h, image.desc(), src);
    SatGenerator sat(ctx);
    sat.set32BitAccessOnly(access32Only);
    const auto out = sat.record(graph, h, image.desc(),
                                graph.importBuffer("sat table", table.handle(), table.size()),
                                graph.importBuffer("sat mean", mean.handle(), 16), "sat source");
    graph.exportBuffer(out.table, Access::HostRead);
    if (out.mean.valid()) graph.exportBuffer(out.mean, Access::HostRead);
    graph.run(ctx, alloc);
    table.invalidate();
    run.table.resize(run.layout.bytes / 4);
    std::memcpy(run.table.data(), table.mapped(), run.layout.bytes);
    mean.invalidate();
    std::memcpy(run.mean, mean.mapped(), 16);
    return run;
}

ImageData randomU8(uint32_t w, uint32_t h, uint32_t c, ColorSpace cs, uint8_t lo, uint32_t seed) {
    ImageData img = ImageData::make(w, h, c, PixelType::U8, cs);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> d(lo, 255);
    for (std::byte& b : img.bytes)
        b = std::byte(d(rng));
    return img;
}

class SatInteger : public GpuTest,
                   public ::testing::WithParamInterface<std::tuple<uint32_t, uint32_t, VkFormat>> {
};

void expectExactIntegerTable(Context& ctx, Allocator& alloc, uint32_t w, uint32_t h,
                             VkFormat format, bool transferSrc, bool access32Only = false) {
    const uint32_t channels = format == VK_FORMAT_R8_UNORM ? 1 : 4;
    // Values 200..255 push the largest sums close to 2^32 at 4096^2.
    const ImageData src = randomU8(
        w, h, channels, format == VK_FORMAT_R8G8B8A8_SRGB ? ColorSpace::SRGB : ColorSpace::Linear,
        200, w + h);
    const auto t0 = std::chrono::steady_clock::now();
    const SatRun gpu = runSat(ctx, alloc, src, format, transferSrc, 0, access32Only);
    const auto ref = satInteger(src);
    ASSERT_EQ(gpu.layout.channels, channels);
    ASSERT_EQ(gpu.table.size(), ref.size());
    size_t differ = 0;
    for (size_t i = 0; i < ref.size(); ++i)
        differ += gpu.table[i] != ref[i];
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "[ measured ] integer SAT (%s%s) %ux%u x%u: %zu of %zu entries differ; largest %llu (2^32 "
        "= %llu); %.0f ms incl. CPU reference\n",
        transferSrc ? "strips" : "scans",
        !transferSrc                                  ? ""
        : access32Only || !ctx.features().shaderInt64 ? ", 32-bit accesses only"
                                                      : ", int64 variants where they apply",
        w, h, channels, differ, ref.size(), (unsigned long long)ref.back(), 1ull << 32, ms);
    EXPECT_EQ(differ, 0u);
}

TEST_P(SatInteger, EqualsCpuTableExactly) {
    const auto [w, h, format] = GetParam();
    expectExactIntegerTable(ctx(), allocator(), w, h, format, false);
}

// The same with TRANSFER_SRC on the source: the strip path where it applies (R8 with
// width % 4 == 0, RGBA8), partial last strips included; 37x23 R8 still takes the scans.
class SatIntegerStrips
    : public GpuTest,
      public ::testing::WithParamInterface<std::tuple<uint32_t, uint32_t, VkFormat>> {};

TEST_P(SatIntegerStrips, EqualsCpuTableExactly) {
    const auto [w, h, format] = GetParam();
    expectExactIntegerTable(ctx(), allocator(), w, h, format, true);
}

// The strip path with 32-bit accesses only (the fallback for devices without shaderInt64; the
// cases above take the 64-bit variants where the device has the feature, as lavapipe does):
// strips_wide (R8, width % 512) and strips_lane4 (RGBA8, width % 32; 4096^2 split in two ranges).
class SatIntegerStrips32
    : public GpuTest,
      public ::testing::WithParamInterface<std::tuple<uint32_t, uint32_t, VkFormat>> {};

TEST_P(SatIntegerStrips32, EqualsCpuTableExactly) {
    const auto [w, h, format] = GetParam();
    expectExactIntegerTable(ctx(), allocator(), w, h, format, true, true);
}

auto satCaseName = [](const auto& info) {
    return std::to_string(std::get<0>(info.param)) + "x" + std::to_string(std::get<1>(info.param)) +
           "_" +
           (std::get<2>(info.param) == VK_FORMAT_R8_UNORM        ? "r8"
            : std::get<2>(info.param) == VK_FORMAT_R8G8B8A8_SRGB ? "rgba8_srgb"
                                                                 : "rgba8");
};

INSTANTIATE_TEST_SUITE_P(Strips, SatIntegerStrips,
                         ::testing::Values(std::make_tuple(4096u, 4096u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(4096u, 4096u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(1024u, 1024u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(300u, 157u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(4u, 1u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(37u, 23u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(301u, 157u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(1u, 5u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(64u, 48u, VK_FORMAT_R8G8B8A8_SRGB),
                                           // width % 32 == 0: an invocation per strip
                                           // (strips_lane*), some with a partial last workgroup
                                           std::make_tuple(1536u, 7u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(96u, 5u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(128u, 3u, VK_FORMAT_R8G8B8A8_SRGB),
                                           std::make_tuple(288u, 4u, VK_FORMAT_R8G8B8A8_UNORM),
                                           // rows of whole uvec4s, partial last strip (offsets
                                           // 16 bytes at a time, strips.comp)
                                           std::make_tuple(48u, 5u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(36u, 9u, VK_FORMAT_R8G8B8A8_UNORM),
                                           // a table over maxStorageBufferRange (128 MB on
                                           // lavapipe): bound as two ranges, split by rows
                                           std::make_tuple(4095u, 4096u, VK_FORMAT_R8G8B8A8_UNORM)),
                         satCaseName);

INSTANTIATE_TEST_SUITE_P(Strips, SatIntegerStrips32,
                         ::testing::Values(std::make_tuple(4096u, 4096u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(4096u, 4096u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(1024u, 8u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(288u, 4u, VK_FORMAT_R8G8B8A8_UNORM)),
                         satCaseName);

INSTANTIATE_TEST_SUITE_P(Sizes, SatInteger,
                         ::testing::Values(std::make_tuple(4096u, 4096u, VK_FORMAT_R8_UNORM),
                                           // rows buffer and table bound as two ranges
                                           std::make_tuple(4096u, 4096u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(37u, 23u, VK_FORMAT_R8_UNORM),
                                           std::make_tuple(301u, 157u, VK_FORMAT_R8G8B8A8_UNORM),
                                           std::make_tuple(64u, 48u, VK_FORMAT_R8G8B8A8_SRGB)),
                         [](const auto& info) {
                             return std::to_string(std::get<0>(info.param)) + "x" +
                                    std::to_string(std::get<1>(info.param)) + "_" +
                                    (std::get<2>(info.param) == VK_FORMAT_R8_UNORM ? "r8"
                                     : std::get<2>(info.param) == VK_FORMAT_R8G8B8A8_SRGB
                                         ? "rgba8_srgb"
                                         : "rgba8");
                         });

class SatFloat : public GpuTest,
                 public ::testing::WithParamInterface<std::tuple<uint32_t, uint32_t, VkFormat>> {};

// Box means over random rectangles from the GPU table (+ mean x area), from a naive float32
// table, and from the double table; errors relative to the image's value range.
TEST_P(SatFloat, ErrorAgainstDoubleIsMeasured) {
    const auto [w, h, format] = GetParam();
    const bool half = format == VK_FORMAT_R16G16B16A16_SFLOAT || format == VK_FORMAT_R16_SFLOAT;
    const uint32_t channels =
        format == VK_FORMAT_R32_SFLOAT || format == VK_FORMAT_R16_SFLOAT ? 1 : 4;
    ImageData src =
        ImageData::make(w, h, channels, half ? PixelType::F16 : PixelType::F32, ColorSpace::Linear);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> d(0.5f, 1.5f); // HDR-ish radiance, all positive
    for (size_t i = 0; i < size_t(w) * h * channels; ++i) {
        if (half)
            src.data<uint16_t>()[i] = glm::packHalf1x16(d(rng));
        else
            src.data<float>()[i] = d(rng);
    }
    const SatRun gpu = runSat(ctx(), allocator(), src, format);
    const auto ref = satDouble(src);
    // Naive float32 table, same scan order as the GPU (rows, then columns), no mean subtracted.
    std::vector<float> naive(ref.size());
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t k = 0; k < channels; ++k) {
            float row = 0;
            for (uint32_t x = 0; x < w; ++x) {
                const size_t i = (size_t(y) * w + x) * channels + k;
                row += half ? glm::unpackHalf1x16(src.data<uint16_t>()[i]) : src.data<float>()[i];
                naive[i] = row + (y ? naive[i - size_t(w) * channels] : 0.0f);
            }
        }
    std::vector<float> table(ref.size());
    std::memcpy(table.data(), gpu.table.data(), table.size() * 4);
    std::uniform_int_distribution<uint32_t> rx(0, w - 1), ry(0, h - 1);
    double worstGpu = 0, worstNaive = 0;
    for (int n = 0; n < 2000; ++n) {
        uint32_t x0 = rx(rng), x1 = rx(rng), y0 = ry(rng), y1 = ry(rng);
        if (x0 > x1) std::swap(x0, x1);
        if (y0 > y1) std::swap(y0, y1);
        if (n % 2) x1 = std::min(w - 1, x0 + 3), y1 = std::min(h - 1, y0 + 3); // small footprints
        const double area = double(x1 - x0 + 1) * (y1 - y0 + 1);
        for (uint32_t k = 0; k < channels; ++k) {
            const double exact = satBoxSum(ref, w, channels, k, x0, y0, x1, y1) / area;
            const double g =
                double(satBoxSum(table, w, channels, k, x0, y0, x1, y1)) / area + gpu.mean[k];
            const double v = double(satBoxSum(naive, w, channels, k, x0, y0, x1, y1)) / area;
            worstGpu = std::max(worstGpu, std::abs(g - exact));
            worstNaive = std::max(worstNaive, std::abs(v - exact));
        }
    }
    std::printf(
        "[ measured ] float SAT %ux%u x%u (%s): max box-mean error %.3g (mean subtracted, GPU) vs "
        "%.3g (naive float32, CPU), value range 1.0\n",
        w, h, channels, half ? "F16" : "F32", worstGpu, worstNaive);
    EXPECT_LT(worstGpu, 1e-4); // measured ~2e-6 at 1024^2
    EXPECT_LE(worstGpu, worstNaive);
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, SatFloat,
    ::testing::Values(std::make_tuple(1024u, 1024u, VK_FORMAT_R32_SFLOAT),
                      std::make_tuple(257u, 129u, VK_FORMAT_R16G16B16A16_SFLOAT),
                      std::make_tuple(512u, 512u, VK_FORMAT_R32G32B32A32_SFLOAT),
                      // a table over maxStorageBufferRange (134.6 MB > 128 MiB on lavapipe):
                      // rows and table bound as two ranges
                      std::make_tuple(2900u, 2900u, VK_FORMAT_R32G32B32A32_SFLOAT)),
    [](const auto& info) {
        return std::to_string(std::get<0>(info.param)) + "x" +
               std::to_string(std::get<1>(info.param)) + "_" +
               std::to_string(int(std::get<2>(info.param)));
    });

class SatIntegerStripsLargeBuffer : public GpuTest {};

// A table buffer larger than one storage binding may cover, for a small table: only the table's
// bytes are bound (any validation message fails the test), and the entries are exact.
TEST_F(SatIntegerStripsLargeBuffer, TableBufferOverBindingLimit) {
    const ImageData src = randomU8(512, 64, 1, ColorSpace::Linear, 200, 7);
    const SatRun gpu =
        runSat(ctx(), allocator(), src, VK_FORMAT_R8_UNORM, true, VkDeviceSize(160) << 20);
    const auto ref = satInteger(src);
    EXPECT_TRUE(std::equal(gpu.table.begin(), gpu.table.end(), ref.begin(), ref.end()));
}

class SatErrors : public GpuTest {};

TEST_F(SatErrors, BadInputIsAClearInputError) {
    auto message = [](ImageDesc d) {
        try {
            satLayout(d, "tex");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    ImageDesc d{ImageKind::Image2D, VK_FORMAT_R8_UNORM, 0, 0};
    EXPECT_NE(message(d).find("is empty"), std::string::npos) << message(d);
    d = {ImageKind::Image2D, VK_FORMAT_R8_UNORM, 4097, 4096};
    EXPECT_NE(message(d).find("overflow"), std::string::npos) << message(d);
    d = {ImageKind::Image2D, VK_FORMAT_B8G8R8A8_UNORM, 16, 16};
    EXPECT_NE(message(d).find("not supported"), std::string::npos) << message(d);
    d = {ImageKind::Cube, VK_FORMAT_R8_UNORM, 16, 16};
    EXPECT_NE(message(d).find("2D"), std::string::npos) << message(d);
    d = {ImageKind::Image2D, VK_FORMAT_R32_SFLOAT, 8192, 8192};
    EXPECT_EQ(message(d), "no error"); // float tables have no overflow bound
}

} // namespace
} // namespace texel::test
