// The baked solid texture's 3D mip chain (passes/procedural/solid_volume.h): every level the GPU
// makes is checked against a CPU box filter (2x2x2, 3 taps along an odd side) of the level below
// as the GPU stored it, and a deep level against the CPU chain run from level 0 in double.
// An odd size (20 -> 10 -> 5 -> 2 -> 1) takes both the 2- and the 3-tap cases.
#include "engine/io/color.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "passes/procedural/solid_volume.h"
#include "passes/technique.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace texel::test {
namespace {

class SolidVolume : public GpuTest {};

// An RGBA volume in double.
struct Volume {
    uint32_t n = 0;
    std::vector<glm::dvec4> texels;
    glm::dvec4& at(uint32_t x, uint32_t y, uint32_t z) {
        return texels[(size_t(z) * n + y) * n + x];
    }
    const glm::dvec4& at(uint32_t x, uint32_t y, uint32_t z) const {
        return texels[(size_t(z) * n + y) * n + x];
    }
};

// The documented box: texels 2x, 2x + 1 per axis, and 2x + 2 for the last one of an odd side.
Volume boxDown(const Volume& v) {
    Volume out;
    out.n = std::max(1u, v.n / 2);
    out.texels.resize(size_t(out.n) * out.n * out.n);
    auto taps = [&](uint32_t x) -> std::pair<uint32_t, uint32_t> {
        if (v.n == 1) return {0, 1};
        return {2 * x, (x == out.n - 1 && v.n % 2 == 1) ? 3u : 2u};
    };
    for (uint32_t z = 0; z < out.n; ++z)
        for (uint32_t y = 0; y < out.n; ++y)
            for (uint32_t x = 0; x < out.n; ++x) {
                const auto [x0, cx] = taps(x);
                const auto [y0, cy] = taps(y);
                const auto [z0, cz] = taps(z);
                glm::dvec4 sum(0.0);
                for (uint32_t k = 0; k < cz; ++k)
                    for (uint32_t j = 0; j < cy; ++j)
                        for (uint32_t i = 0; i < cx; ++i)
                            sum += v.at(x0 + i, y0 + j, z0 + k);
                out.at(x, y, z) = sum / double(cx * cy * cz);
            }
    return out;
}

double maxDifference(const Volume& a, const Volume& b) {
    double worst = 0;
    for (size_t i = 0; i < a.texels.size(); ++i) {
        const glm::dvec4 d = glm::abs(a.texels[i] - b.texels[i]);
        worst = std::max({worst, d.x, d.y, d.z, d.w});
    }
    return worst;
}

TEST_F(SolidVolume, MipLevelsAreBoxFiltersOfTheLevelBelow) {
    Scene scene = loadSceneText(R"(
[[mesh]]
shape = "sphere"
[mesh.material]
texture = "marble"
solid_eval = "baked"
solid_resolution = 20
solid_frequency = 3.0
)",
                                "solid_volume", testOutputDir());
    checkTechniques(scene);
    const Material& material = scene.meshes[0].material;
    SolidVolumeBaker baker(ctx(), allocator());
    const std::optional<DerivedImage> plan = baker.plan(material, nullptr);
    ASSERT_TRUE(plan.has_value());
    ImageDesc desc = plan->desc;
    ASSERT_EQ(desc.mipLevels, solidVolumeLevels(20));
    ASSERT_EQ(desc.mipLevels, 5u);
    desc.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

    // Every level copied into one host buffer, level after level.
    std::vector<VkDeviceSize> offsets;
    VkDeviceSize bytes = 0;
    for (uint32_t l = 0; l < desc.mipLevels; ++l) {
        offsets.push_back(bytes);
        const VkDeviceSize side = mipSize(desc.width, l);
        bytes += side * side * side * 8; // RGBA16F
    }
    Buffer readback(allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                    "solid volume levels");
    RenderGraph g;
    const ImageHandle image = g.createImage("solid volume", desc);
    const ImageHandle baked = baker.record(g, material, {}, image, desc);
    struct Data {
        ImageHandle volume;
        BufferHandle out;
    };
    const BufferHandle out = g.importBuffer("solid volume levels", readback.handle(), bytes);
    const uint32_t levels = desc.mipLevels, n = desc.width;
    const Data& data = g.addPass<Data>(
        "read the levels", PassKind::Transfer,
        [&](PassBuilder& b, Data& d) {
            d.volume = b.read(baked, Access::TransferSrc);
            d.out = b.write(out, Access::TransferDst);
        },
        [&](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            std::vector<VkBufferImageCopy> regions;
            for (uint32_t l = 0; l < levels; ++l) {
                VkBufferImageCopy r{};
                r.bufferOffset = offsets[l];
                r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
                const uint32_t side = mipSize(n, l);
                r.imageExtent = {side, side, side};
                regions.push_back(r);
            }
            vkCmdCopyImageToBuffer(cmd, res.image(d.volume), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   res.buffer(d.out), uint32_t(regions.size()), regions.data());
        });
    g.exportBuffer(data.out, Access::HostRead);
    g.run(ctx(), allocator());
    readback.invalidate();

    std::vector<Volume> gpu(levels);
    for (uint32_t l = 0; l < levels; ++l) {
        Volume& v = gpu[l];
        v.n = mipSize(n, l);
        v.texels.resize(size_t(v.n) * v.n * v.n);
        const auto* half = reinterpret_cast<const uint16_t*>(readback.mapped() + offsets[l]);
        for (size_t i = 0; i < v.texels.size(); ++i)
            v.texels[i] = {halfToFloat(half[4 * i]), halfToFloat(half[4 * i + 1]),
                           halfToFloat(half[4 * i + 2]), halfToFloat(half[4 * i + 3])};
    }
    // Half floats below 1 are spaced <= 2^-11: the stored mean is within half of that.
    Volume chain = gpu[0];
    for (uint32_t l = 1; l < levels; ++l) {
        chain = boxDown(chain);
        const double step = maxDifference(gpu[l], boxDown(gpu[l - 1]));
        const double fromBase = maxDifference(gpu[l], chain);
        std::printf("[ measured ] level %u (%u^3): max |GPU - box(GPU level %u)| = %.2e, max |GPU "
                    "- CPU chain from level 0| = %.2e\n",
                    l, gpu[l].n, l - 1, step, fromBase);
        EXPECT_LT(step, 6e-4) << l;
        EXPECT_LT(fromBase, 1.5e-3) << l;
    }
    // The chain really filters: the 1^3 level is the volume's mean, not one of its texels.
    double spread = 0;
    for (const glm::dvec4& t : gpu[0].texels)
        spread = std::max(spread, std::abs(t.x - gpu[levels - 1].texels[0].x));
    EXPECT_GT(spread, 0.1);
}

// The volume's format and levels follow the texture and the keys: one grey channel for the
// grey kinds, RGBA for wood and marble; 16-bit float or 8-bit UNORM (solid_precision); the full
// chain or level 0 alone (solid_mips).
TEST_F(SolidVolume, FormatFollowsTheTexturePrecisionAndMips) {
    auto planOf = [&](const std::string& material) {
        Scene scene = loadSceneText("[[mesh]]\nshape = \"sphere\"\n[mesh.material]\n"
                                    "solid_eval = \"baked\"\nsolid_resolution = 32\n" +
                                        material,
                                    "solid_volume", testOutputDir());
        checkTechniques(scene);
        SolidVolumeBaker baker(ctx(), allocator());
        return baker.plan(scene.meshes[0].material, nullptr)->desc;
    };
    const struct {
        const char* material;
        VkFormat format;
        uint32_t levels;
    } cases[] = {
        {"texture = \"fbm\"\n", VK_FORMAT_R16_SFLOAT, 6},
        {"texture = \"turbulence\"\nsolid_precision = \"byte\"\n", VK_FORMAT_R8_UNORM, 6},
        {"texture = \"noise\"\nsolid_mips = false\n", VK_FORMAT_R16_SFLOAT, 1},
        {"texture = \"spectral3d\"\n", VK_FORMAT_R16_SFLOAT, 6},
        {"texture = \"wood\"\n", VK_FORMAT_R16G16B16A16_SFLOAT, 6},
        {"texture = \"marble\"\nsolid_precision = \"byte\"\nsolid_mips = false\n",
         VK_FORMAT_R8G8B8A8_UNORM, 1},
    };
    for (const auto& c : cases) {
        const ImageDesc desc = planOf(c.material);
        EXPECT_EQ(desc.format, c.format) << c.material;
        EXPECT_EQ(desc.mipLevels, c.levels) << c.material;
    }
}

// Where a view magnifies a baked volume over a whole plane (solidVolumeMagnified, passes/
// material/solid_magnification.h), the forward pass samples it at level 0 alone (a maxLod 0
// sampler): the same picture as the whole chain, which is what that sampler promises. The
// texture3d quad of texel-bench-solid, small: a 16^3 volume (8 texels a unit) at 128^2 is at most
// ~0.3 texels a pixel; a 64^3 one at 256^2 is minified at the far corner (the bound says no).
TEST_F(SolidVolume, LevelZeroWhereMagnifiedDrawsTheChainsPicture) {
    for (const auto& [resolution, pixels] : {std::pair{16, 128u}, std::pair{64, 256u}}) {
        auto render = [&, resolution = resolution, pixels = pixels](bool levelZero) {
            const std::string text =
                "[camera]\nposition = [0.647, 0.0, 2.415]\ntarget = [0.0, 0.0, 0.0]\nfov = 60\n"
                "[[light]]\ntype = \"directional\"\ndirection = [-0.4, -0.6, -0.7]\n"
                "[[mesh]]\nshape = \"plane\"\nrotate = [90.0, 0.0, 0.0]\n[mesh.material]\n"
                "texture = \"fbm\"\nsolid_octaves = 6\nsolid_frequency = 4.0\n"
                "solid_eval = \"baked\"\nsolid_resolution = " +
                std::to_string(resolution) + "\n[output]\nwidth = " + std::to_string(pixels) +
                "\nheight = " + std::to_string(pixels) + "\n";
            FrameRendererOptions options;
            options.solidLevelZeroWhenMagnified = levelZero;
            FrameRenderer renderer(ctx(), allocator(), loadSceneText(text, "level-zero", "."),
                                   kDisplayFormat, options);
            return renderer.render().display;
        };
        const ImageData chain = render(false), levelZero = render(true);
        ASSERT_EQ(chain.bytes.size(), levelZero.bytes.size());
        size_t differing = 0;
        for (size_t i = 0; i < chain.bytes.size(); ++i)
            differing += chain.bytes[i] != levelZero.bytes[i];
        std::printf("[ measured ] %d^3 at %u^2: %zu of %zu bytes differ\n", resolution, pixels,
                    differing, chain.bytes.size());
        EXPECT_EQ(differing, 0u);
    }
}

} // namespace
} // namespace texel::test
