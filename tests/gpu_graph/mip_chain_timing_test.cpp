// A mip chain built by per-level vkCmdBlitImage passes (TransferSrc mip i -> TransferDst mip
// i+1) must raise no synchronization-validation message and give the right texels; timings
// come back for every pass.
#include "gpu_graph_fixture.h"

#include <cstdio>
#include <vector>

using namespace texel;
using namespace texel::test;

namespace {

struct Copy {
    BufferHandle src;
    ImageHandle dst;
};
struct Blit {
    ImageHandle image;
};
struct Readback {
    ImageHandle src;
    BufferHandle dst;
};

constexpr uint32_t kSize = 64;
constexpr uint8_t kTexel[4] = {10, 200, 30, 255};

// Builds: upload level 0 -> blit chain -> copy every level into `readback` (levels packed).
ImageHandle buildChain(RenderGraph& g, Buffer& staging, Image& texture, Buffer& readback) {
    BufferHandle src = g.importBuffer("staging", staging.handle(), staging.size());
    ImageHandle tex = g.importImage("texture", external(texture));
    BufferHandle out = g.importBuffer("mip readback", readback.handle(), readback.size());
    const uint32_t levels = texture.desc().mipLevels;

    ImageHandle h =
        g.addPass<Copy>(
             "upload level 0", PassKind::Transfer,
             [&](PassBuilder& b, Copy& d) {
                 d.src = b.read(src, Access::TransferSrc);
                 d.dst = b.transferDst(tex, Subresource::mip(0));
             },
             [](const PassResources& r, const Copy& d, VkCommandBuffer cmd) {
                 const VkBufferImageCopy region = copyRegion(kSize, kSize);
                 vkCmdCopyBufferToImage(cmd, r.buffer(d.src), r.image(d.dst),
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
             })
            .dst;
    for (uint32_t level = 1; level < levels; ++level) {
        h = g.addPass<Blit>(
                 "blit mip " + std::to_string(level), PassKind::Transfer,
                 [&](PassBuilder& b, Blit& d) {
                     b.transferSrc(h, Subresource::mip(level - 1));
                     d.image = b.transferDst(h, Subresource::mip(level));
                 },
                 [level](const PassResources& r, const Blit& d, VkCommandBuffer cmd) {
                     const VkExtent2D s = r.extent(d.image, level - 1),
                                      t = r.extent(d.image, level);
                     VkImageBlit blit{};
                     blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
                     blit.srcOffsets[1] = {int32_t(s.width), int32_t(s.height), 1};
                     blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
                     blit.dstOffsets[1] = {int32_t(t.width), int32_t(t.height), 1};
                     vkCmdBlitImage(cmd, r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                    r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                                    &blit, VK_FILTER_LINEAR);
                 })
                .image;
    }
    const Readback& rb = g.addPass<Readback>(
        "read back all levels", PassKind::Transfer,
        [&](PassBuilder& b, Readback& d) {
            d.src = b.transferSrc(h); // every level
            d.dst = b.write(out, Access::TransferDst);
        },
        [levels](const PassResources& r, const Readback& d, VkCommandBuffer cmd) {
            std::vector<VkBufferImageCopy> regions;
            VkDeviceSize offset = 0;
            for (uint32_t m = 0; m < levels; ++m) {
                const VkExtent2D e = r.extent(d.src, m);
                regions.push_back(copyRegion(e.width, e.height, m, offset));
                offset += VkDeviceSize(e.width) * e.height * 4;
            }
            vkCmdCopyImageToBuffer(cmd, r.image(d.src), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   r.buffer(d.dst), uint32_t(regions.size()), regions.data());
        });
    g.exportBuffer(rb.dst, Access::HostRead);
    g.exportImage(h, Access::SampledFragment); // a texture used by later graphs
    return h;
}

VkDeviceSize chainBytes(uint32_t levels) {
    VkDeviceSize bytes = 0;
    for (uint32_t m = 0; m < levels; ++m)
        bytes += VkDeviceSize(mipSize(kSize, m)) * mipSize(kSize, m) * 4;
    return bytes;
}

struct ChainResources {
    Buffer staging, readback;
    Image texture;
};

ChainResources makeChainResources(Allocator& allocator) {
    ImageDesc d = rgba8(kSize, kSize, 0);
    d.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
              VK_IMAGE_USAGE_SAMPLED_BIT;
    Image texture(allocator, d, "graph mip texture");
    Buffer staging(allocator, kSize * kSize * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   MemoryUsage::Upload, "graph mip staging");
    std::vector<uint8_t> pixels(kSize * kSize * 4);
    for (size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = kTexel[i % 4];
    staging.write(pixels.data(), pixels.size());
    Buffer readback(allocator, chainBytes(texture.desc().mipLevels),
                    VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback, "graph mip readback");
    return {std::move(staging), std::move(readback), std::move(texture)};
}

} // namespace

TEST_F(GpuGraph, BlitMipChainHasNoSyncHazardsAndRightTexels) {
    ChainResources res = makeChainResources(allocator());
    const uint32_t levels = res.texture.desc().mipLevels;
    ASSERT_EQ(levels, 7u);
    RenderGraph g;
    buildChain(g, res.staging, res.texture, res.readback);
    g.compile();
    ASSERT_EQ(g.passes().size(), size_t(levels) + 1);
    // Each blit pass transitions exactly its two levels.
    for (uint32_t level = 1; level < levels; ++level) {
        const auto& barriers = g.barriersBefore(level);
        ASSERT_EQ(barriers.size(), 2u) << g.dump();
        EXPECT_EQ(barriers[0].range.baseMip, level - 1);
        EXPECT_EQ(barriers[0].newLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        EXPECT_EQ(barriers[1].range.baseMip, level);
        EXPECT_EQ(barriers[1].newLayout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    }
    g.run(ctx(), allocator());
    expectNoValidationMessages();

    res.readback.invalidate();
    const uint8_t* p = reinterpret_cast<const uint8_t*>(res.readback.mapped());
    size_t wrong = 0;
    for (VkDeviceSize i = 0; i < res.readback.size(); ++i)
        wrong += p[i] != kTexel[i % 4];
    EXPECT_EQ(wrong, 0u);
}

TEST_F(GpuGraph, TimingsForEveryPass) {
    if (!ctx().features().timestamps) GTEST_SKIP() << "device has no timestamps";
    ChainResources res = makeChainResources(allocator());
    RenderGraph g;
    buildChain(g, res.staging, res.texture, res.readback);
    // A graphics pass too, so the approximate flag is exercised.
    struct Clear {
        ImageHandle image;
    };
    ImageHandle color = g.createImage("timed color", rgba8(256, 256));
    const Clear& clear = g.addPass<Clear>(
        "clear 256", PassKind::Graphics,
        [&](PassBuilder& b, Clear& d) {
            d.image = b.colorAttachment(color, AttachmentLoad::clearColor(1, 1, 1, 1));
        },
        [](const PassResources&, const Clear&, VkCommandBuffer) {});
    g.exportImage(clear.image, Access::SampledFragment);
    g.compile();

    for (bool perPass : {false, true}) {
        SCOPED_TRACE(perPass ? "submit per pass" : "one submit");
        const std::vector<PassTiming> timings =
            g.run(ctx(), allocator(), {.timings = true, .submitPerPass = perPass});
        ASSERT_EQ(timings.size(), g.passes().size());
        for (size_t i = 0; i < timings.size(); ++i) {
            EXPECT_EQ(timings[i].name, g.passes()[i].name);
            EXPECT_GE(timings[i].ms, 0.0);
            const bool graphics = g.passes()[i].kind == PassKind::Graphics;
            EXPECT_EQ(timings[i].approximate, graphics && !perPass) << timings[i].name;
            std::printf("[ measured ] %s %-22s %8.3f ms%s\n", perPass ? "per-pass" : "one-submit",
                        timings[i].name.c_str(), timings[i].ms,
                        timings[i].approximate ? " (approximate)" : "");
        }
    }
}

TEST_F(GpuGraph, SecondGraphPicksUpExportedTexture) {
    ChainResources res = makeChainResources(allocator());
    {
        RenderGraph g;
        buildChain(g, res.staging, res.texture, res.readback);
        g.run(ctx(), allocator());
    }
    // The chain was exported as SampledFragment: a later graph imports it in that state and
    // copies level 1 out (a transition SHADER_READ_ONLY -> TRANSFER_SRC after fragment reads).
    Buffer out(allocator(), 32 * 32 * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
               "level 1");
    RenderGraph g;
    ImageHandle tex =
        g.importImage("texture", external(res.texture), ImageState::after(Access::SampledFragment));
    BufferHandle dst = g.importBuffer("level 1", out.handle(), out.size());
    const Readback& rb = g.addPass<Readback>(
        "copy level 1", PassKind::Transfer,
        [&](PassBuilder& b, Readback& d) {
            d.src = b.transferSrc(tex, Subresource::mip(1));
            d.dst = b.write(dst, Access::TransferDst);
        },
        [](const PassResources& r, const Readback& d, VkCommandBuffer cmd) {
            const VkBufferImageCopy region = copyRegion(32, 32, 1);
            vkCmdCopyImageToBuffer(cmd, r.image(d.src), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   r.buffer(d.dst), 1, &region);
        });
    g.exportBuffer(rb.dst, Access::HostRead);
    g.exportImage(tex, Access::SampledFragment);
    g.run(ctx(), allocator());
    out.invalidate();
    const uint8_t* p = reinterpret_cast<const uint8_t*>(out.mapped());
    EXPECT_EQ(int(p[1]), int(kTexel[1]));
}
