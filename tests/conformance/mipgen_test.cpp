// Compute mip generation (passes/mipgen) against the independent CPU reference
// (buildStoredMipChain: same quantization, double-precision filtering): every level of every
// layer within 1 LSB for 8-bit formats, 1e-5 relative for RGBA32F and one half ULP for RGBA16F;
// power-of-two and odd sizes, 1xN / Nx1, cube and 2D array, sRGB and linear.
#include "engine/core/error.h"
#include "engine/reference/mip_chain.h"
#include "engine/render/upload.h"
#include "passes/mipgen/mip_generator.h"
#include "passes/mipgen/mip_io.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/packing.hpp>

#include <cmath>
#include <memory>
#include <random>

namespace texel::test {
namespace {

struct Case {
    const char* name;
    ImageKind kind;
    VkFormat format;
    uint32_t width, height, layers;
    MipFilter filter = MipFilter::Box;
};

PixelType pixelType(VkFormat f) {
    return f == VK_FORMAT_R16G16B16A16_SFLOAT   ? PixelType::F16
           : f == VK_FORMAT_R32G32B32A32_SFLOAT ? PixelType::F32
                                                : PixelType::U8;
}

// Smooth gradients plus noise, so both averaging and rounding are exercised.
ImageData randomLevel0(uint32_t w, uint32_t h, PixelType type, ColorSpace cs, uint32_t seed) {
    ImageData img = ImageData::make(w, h, 4, type, cs);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> noise(0.0f, 1.0f);
    for (size_t i = 0; i < size_t(w) * h * 4; ++i) {
        const float v = noise(rng);
        if (type == PixelType::U8)
            img.data<uint8_t>()[i] = uint8_t(std::lround(v * 255.0f));
        else if (type == PixelType::F16)
            img.data<uint16_t>()[i] = glm::packHalf1x16(v * 8.0f - 2.0f);
        else
            img.data<float>()[i] = v * 100.0f - 20.0f;
    }
    return img;
}

ImageData layerOf(const ImageData& stacked, uint32_t height, uint32_t layer) {
    ImageData out =
        ImageData::make(stacked.width, height, stacked.channels, stacked.type, stacked.colorSpace);
    std::memcpy(out.bytes.data(), stacked.bytes.data() + layer * out.byteSize(), out.byteSize());
    return out;
}

double component(const ImageData& img, size_t i) {
    if (img.type == PixelType::U8) return img.data<uint8_t>()[i];
    if (img.type == PixelType::F16) return glm::unpackHalf1x16(img.data<uint16_t>()[i]);
    return img.data<float>()[i];
}

// Error in the format's unit: LSBs (U8), half ULPs (F16) or relative error (F32).
double errorOf(const ImageData& gpu, const ImageData& ref, size_t i) {
    const double a = component(gpu, i), b = component(ref, i);
    if (gpu.type == PixelType::U8) return std::abs(a - b);
    if (gpu.type == PixelType::F16) {
        const double ulp =
            std::ldexp(1.0, std::max(-14, std::ilogb(std::max(std::abs(b), 1e-30))) - 10);
        return std::abs(a - b) / ulp;
    }
    return std::abs(a - b) / std::max(std::abs(b), 1.0);
}

class Mipgen : public GpuTest, public ::testing::WithParamInterface<Case> {};

enum class Chain {
    Compute,         // MipGenerator as used: three levels per pass where the sizes allow
    ComputePerLevel, // MipGenerator's one-level-per-pass fallback only
    Blit,            // the vkCmdBlitImage chain
};

// Runs level-0 upload -> chain -> readback of every level and layer.
std::vector<std::vector<ImageData>> generate(Allocator& alloc, Context& ctx, const Case& c,
                                             const ImageData& level0, Chain chain) {
    ImageDesc desc;
    desc.kind = c.kind;
    desc.format = c.format;
    desc.width = c.width;
    desc.height = c.height;
    desc.layers = c.layers;
    desc.mipLevels = 0;
    desc.mutableFormat = true;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image image(alloc, desc, c.name);
    desc = image.desc();

    RenderGraph graph;
    std::deque<Buffer> staging;
    ImageHandle h = graph.importImage(c.name, external(image));
    h = uploadLevel0(graph, alloc, staging, h, desc, level0);
    MipGenerator mips(ctx);
    mips.setPerLevelOnly(chain == Chain::ComputePerLevel);
    h = chain == Chain::Blit ? recordBlitChain(graph, h, desc)
                             : mips.record(graph, h, desc, c.filter, c.name);
    std::vector<std::vector<std::unique_ptr<Readback>>> reads(desc.layers);
    for (uint32_t layer = 0; layer < desc.layers; ++layer)
        for (uint32_t m = 0; m < desc.mipLevels; ++m)
            reads[layer].push_back(std::make_unique<Readback>(
                alloc, graph, h, desc,
                std::string(c.name) + " l" + std::to_string(layer) + " m" + std::to_string(m), m,
                layer));
    graph.run(ctx, alloc);
    std::vector<std::vector<ImageData>> out(desc.layers);
    for (uint32_t layer = 0; layer < desc.layers; ++layer)
        for (auto& r : reads[layer])
            out[layer].push_back(r->result());
    return out;
}

TEST_P(Mipgen, EveryLevelMatchesCpuReference) {
    const Case& c = GetParam();
    const uint32_t layers = layerCount({.kind = c.kind, .layers = c.layers});
    const ColorSpace cs =
        c.format == VK_FORMAT_R8G8B8A8_SRGB ? ColorSpace::SRGB : ColorSpace::Linear;
    const ImageData level0 = randomLevel0(c.width, c.height * layers, pixelType(c.format), cs, 7);
    const auto gpu = generate(allocator(), ctx(), Case{c}, level0, Chain::Compute);
    const MipReduce reduce = c.filter == MipFilter::Box       ? MipReduce::Box
                             : c.filter == MipFilter::Lanczos ? MipReduce::Lanczos2
                             : c.filter == MipFilter::Min     ? MipReduce::Min
                                                              : MipReduce::Max;
    // One step (GPU level m vs the CPU filter applied to the GPU's level m-1) isolates each
    // level's own rounding; the whole chain (vs a chain the CPU built alone) adds up the
    // differences in rounding of every level above. Lanczos (sin() in float, cancelling lobes)
    // gets 1e-4 relative on floats.
    const PixelType type = pixelType(c.format);
    const bool lanczos = c.filter == MipFilter::Lanczos;
    const double stepLimit = type == PixelType::F32 ? (lanczos ? 1e-4 : 1e-5) : 1.0;
    const double chainLimit = type == PixelType::F16 ? 4.0 : stepLimit;
    double worstStep = 0, worstChain = 0;
    auto maxError = [](const ImageData& a, const ImageData& b) {
        double e = 0;
        for (size_t i = 0; i < size_t(b.width) * b.height * 4; ++i)
            e = std::max(e, errorOf(a, b, i));
        return e;
    };
    for (uint32_t layer = 0; layer < layers; ++layer) {
        const auto ref = buildStoredMipChain(layerOf(level0, c.height, layer), reduce);
        ASSERT_EQ(gpu[layer].size(), ref.size());
        for (size_t m = 1; m < ref.size(); ++m) {
            ASSERT_EQ(gpu[layer][m].width, ref[m].width) << "level " << m;
            ASSERT_EQ(gpu[layer][m].height, ref[m].height) << "level " << m;
            const double step =
                maxError(gpu[layer][m], reduceStoredLevel(gpu[layer][m - 1], reduce));
            const double chain = maxError(gpu[layer][m], ref[m]);
            EXPECT_LE(step, stepLimit) << c.name << " layer " << layer << " level " << m;
            EXPECT_LE(chain, chainLimit) << c.name << " layer " << layer << " level " << m;
            worstStep = std::max(worstStep, step);
            worstChain = std::max(worstChain, chain);
        }
    }
    const char* unit = type == PixelType::U8    ? "LSB"
                       : type == PixelType::F16 ? "half ULP"
                                                : "relative";
    std::printf(
        "[ measured ] mipgen %s %s %ux%u x%u layers, %zu levels: max error per level %.3g %s, "
        "whole chain %.3g %s\n",
        c.name, mipFilterName(c.filter), c.width, c.height, layers, gpu[0].size(), worstStep, unit,
        worstChain, unit);
}

constexpr VkFormat SRGB = VK_FORMAT_R8G8B8A8_SRGB, UNORM = VK_FORMAT_R8G8B8A8_UNORM,
                   F16 = VK_FORMAT_R16G16B16A16_SFLOAT, F32 = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr ImageKind K2D = ImageKind::Image2D, CUBE = ImageKind::Cube, ARRAY = ImageKind::Array2D;

INSTANTIATE_TEST_SUITE_P(
    Box, Mipgen,
    ::testing::Values(
        Case{"unorm_64", K2D, UNORM, 64, 64, 1}, Case{"f32_64x32", K2D, F32, 64, 32, 1},
        Case{"srgb_64", K2D, SRGB, 64, 64, 1}, Case{"f16_32", K2D, F16, 32, 32, 1},
        Case{"unorm_37x23", K2D, UNORM, 37, 23, 1}, Case{"srgb_45x29", K2D, SRGB, 45, 29, 1},
        Case{"f32_33x17", K2D, F32, 33, 17, 1}, Case{"f16_27x9", K2D, F16, 27, 9, 1},
        Case{"srgb_1x19", K2D, SRGB, 1, 19, 1}, Case{"f32_19x1", K2D, F32, 19, 1, 1},
        Case{"srgb_cube_16", CUBE, SRGB, 16, 16, 6}, Case{"f16_cube_13", CUBE, F16, 13, 13, 6},
        Case{"unorm_array_20x12x3", ARRAY, UNORM, 20, 12, 3},
        Case{"f32_array_31x31x2", ARRAY, F32, 31, 31, 2}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Filters, Mipgen,
    ::testing::Values(Case{"srgb_lanczos_64", K2D, SRGB, 64, 64, 1, MipFilter::Lanczos},
                      Case{"f32_lanczos_37x21", K2D, F32, 37, 21, 1, MipFilter::Lanczos},
                      Case{"f16_lanczos_array_20x12x3", ARRAY, F16, 20, 12, 3, MipFilter::Lanczos},
                      Case{"unorm_lanczos_cube_12", CUBE, UNORM, 12, 12, 6, MipFilter::Lanczos},
                      Case{"unorm_min_37x23", K2D, UNORM, 37, 23, 1, MipFilter::Min},
                      Case{"f32_max_33x20", K2D, F32, 33, 20, 1, MipFilter::Max}),
    [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace texel::test

namespace texel::test {
namespace {

class MipgenBlit : public GpuTest {};

// The vkCmdBlitImage chain is what the upload path used; the difference is reported, not
// asserted: its filter is implementation-defined (bilinear at destination centres, which for
// odd sizes skips part of the source).
TEST_F(MipgenBlit, DifferenceFromComputeChainIsReported) {
    for (const Case& c :
         {Case{"blit_srgb_64", ImageKind::Image2D, VK_FORMAT_R8G8B8A8_SRGB, 64, 64, 1},
          Case{"blit_unorm_37x23", ImageKind::Image2D, VK_FORMAT_R8G8B8A8_UNORM, 37, 23, 1}}) {
        const ColorSpace cs =
            c.format == VK_FORMAT_R8G8B8A8_SRGB ? ColorSpace::SRGB : ColorSpace::Linear;
        const ImageData level0 = randomLevel0(c.width, c.height, PixelType::U8, cs, 11);
        const auto compute = generate(allocator(), ctx(), c, level0, Chain::Compute);
        const auto blit = generate(allocator(), ctx(), c, level0, Chain::Blit);
        for (size_t m = 1; m < compute[0].size(); ++m) {
            double worst = 0, sum = 0;
            const size_t n = size_t(compute[0][m].width) * compute[0][m].height * 4;
            for (size_t i = 0; i < n; ++i) {
                const double e = errorOf(blit[0][m], compute[0][m], i);
                worst = std::max(worst, e);
                sum += e;
            }
            std::printf(
                "[ measured ] %s level %zu (%ux%u): blit vs compute max %.0f LSB, mean %.3f LSB\n",
                c.name, m, compute[0][m].width, compute[0][m].height, worst, sum / n);
        }
    }
}

class MipgenPaths : public GpuTest {};

// The three-levels-per-pass shaders round every level to its stored format before the next, so
// they compute the same chain as the per-level fallback; what differs is lavapipe's format
// conversions against the shader's own rounding (and, for sRGB, the sampler's decode against the
// shader's): one LSB for 8-bit formats; for RGBA16F (packHalf2x16 against the store's
// conversion) as much as the whole-chain limit of the reference test, 4 half ULPs.
TEST_F(MipgenPaths, ThreeLevelPassesMatchPerLevelChain) {
    for (const Case& c :
         {Case{"paths_srgb_64x48", ImageKind::Image2D, VK_FORMAT_R8G8B8A8_SRGB, 64, 48, 1},
          Case{"paths_srgb_array_24x16x2", ImageKind::Array2D, VK_FORMAT_R8G8B8A8_SRGB, 24, 16, 2},
          Case{"paths_unorm_64x48", ImageKind::Image2D, VK_FORMAT_R8G8B8A8_UNORM, 64, 48, 1},
          Case{"paths_f16_cube_16", ImageKind::Cube, VK_FORMAT_R16G16B16A16_SFLOAT, 16, 16, 6},
          Case{"paths_f32_40x16", ImageKind::Image2D, VK_FORMAT_R32G32B32A32_SFLOAT, 40, 16, 1}}) {
        const uint32_t layers = layerCount({.kind = c.kind, .layers = c.layers});
        const ColorSpace cs =
            c.format == VK_FORMAT_R8G8B8A8_SRGB ? ColorSpace::SRGB : ColorSpace::Linear;
        const ImageData level0 =
            randomLevel0(c.width, c.height * layers, pixelType(c.format), cs, 5);
        const auto grouped = generate(allocator(), ctx(), c, level0, Chain::Compute);
        const auto perLevel = generate(allocator(), ctx(), c, level0, Chain::ComputePerLevel);
        const PixelType type = pixelType(c.format);
        const double limit = type == PixelType::F32 ? 1e-6 : type == PixelType::F16 ? 4.0 : 1.0;
        double worst = 0;
        size_t differing = 0, total = 0;
        for (uint32_t layer = 0; layer < layers; ++layer)
            for (size_t m = 1; m < grouped[layer].size(); ++m) {
                const size_t n = size_t(grouped[layer][m].width) * grouped[layer][m].height * 4;
                for (size_t i = 0; i < n; ++i) {
                    const double e = errorOf(grouped[layer][m], perLevel[layer][m], i);
                    worst = std::max(worst, e);
                    differing += e > 0 ? 1 : 0;
                }
                total += n;
            }
        EXPECT_LE(worst, limit) << c.name;
        std::printf("[ measured ] %s: three-level passes vs per-level chain: max %.3g, %zu of %zu "
                    "values differ\n",
                    c.name, worst, differing, total);
    }
}

class MipgenErrors : public GpuTest {};

TEST_F(MipgenErrors, BadInputIsAClearInputError) {
    MipGenerator mips(ctx());
    auto message = [&](ImageDesc d) {
        try {
            mips.requireSupported(d, "tex");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    ImageDesc ok;
    ok.width = ok.height = 16;
    ok.format = VK_FORMAT_R8G8B8A8_UNORM;
    EXPECT_EQ(message(ok), "no error");
    ImageDesc d = ok;
    d.width = d.height = 0;
    EXPECT_NE(message(d).find("0x0 is empty"), std::string::npos) << message(d);
    d = ok;
    d.width = ctx().features().maxImageDimension2D + 1;
    EXPECT_NE(message(d).find("exceeds the device limit"), std::string::npos) << message(d);
    d = ok;
    d.format = VK_FORMAT_R8G8_UNORM;
    EXPECT_NE(message(d).find("is not supported"), std::string::npos) << message(d);
    d = ok;
    d.format = VK_FORMAT_R8G8B8A8_SRGB;
    EXPECT_NE(message(d).find("mutableFormat"), std::string::npos) << message(d);
    d = ok;
    d.kind = ImageKind::Image3D;
    EXPECT_NE(message(d).find("3D"), std::string::npos) << message(d);
    for (const char* m : {"0x0 is empty", "exceeds", "not supported", "mutableFormat"})
        EXPECT_EQ(message(ok).find(m), std::string::npos);
    std::printf("[ measured ] e.g. \"%s\"\n",
                message(ImageDesc{ImageKind::Image2D, VK_FORMAT_R8G8_UNORM, 8, 8}).c_str());
}

} // namespace
} // namespace texel::test
