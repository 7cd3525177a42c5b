// Per-layer attachments (each pass clears one layer of an array or one cube face, a copy reads
// every layer back) and the TransientCache's bound, on lavapipe with validation and
// synchronization validation on.
#include "engine/graph/transient_cache.h"
#include "gpu_graph_fixture.h"

#include <cmath>
#include <cstring>

using namespace texel;
using namespace texel::test;

namespace {

struct Out {
    ImageHandle image;
    BufferHandle buffer;
};

// A transfer pass copying every layer of mip 0 of `image` into `buffer`, layer after layer.
void addCopyLayers(RenderGraph& g, ImageHandle image, BufferHandle buffer, const ImageDesc& desc,
                   uint32_t texelBytes) {
    const Out& c = g.addPass<Out>(
        "copy layers", PassKind::Transfer,
        [&](PassBuilder& b, Out& d) {
            d.image = b.transferSrc(image, Subresource::mip(0));
            d.buffer = b.write(buffer, Access::TransferDst);
        },
        [desc, texelBytes](const PassResources& r, const Out& d, VkCommandBuffer cmd) {
            std::vector<VkBufferImageCopy> regions;
            for (uint32_t l = 0; l < layerCount(desc); ++l) {
                VkBufferImageCopy region = copyRegion(
                    desc.width, desc.height, 0,
                    VkDeviceSize(l) * desc.width * desc.height * texelBytes, aspectOf(desc.format));
                region.imageSubresource.baseArrayLayer = l;
                regions.push_back(region);
            }
            vkCmdCopyImageToBuffer(cmd, r.image(d.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   r.buffer(d.buffer), uint32_t(regions.size()), regions.data());
        });
    g.exportBuffer(c.buffer, Access::HostRead);
}

const uint8_t* mapped(Buffer& b) {
    b.invalidate();
    return reinterpret_cast<const uint8_t*>(b.mapped());
}

} // namespace

TEST_F(GpuGraph, TwoPassesClearTheTwoLayersOfADepthArray) {
    const ImageDesc desc{.kind = ImageKind::Array2D,
                         .format = VK_FORMAT_D32_SFLOAT,
                         .width = 8,
                         .height = 4,
                         .layers = 2};
    const float values[2] = {0.25f, 0.75f};
    Buffer readback(allocator(), 2 * 8 * 4 * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                    MemoryUsage::Readback, "depth layers readback");
    RenderGraph g;
    ImageHandle depth = g.createImage("depth array", desc);
    for (uint32_t layer = 0; layer < 2; ++layer)
        depth = g.addPass<Out>(
                     "clear layer " + std::to_string(layer), PassKind::Graphics,
                     [&](PassBuilder& b, Out& d) {
                         d.image = b.depthAttachment(depth, values[layer], layer);
                     },
                     [](const PassResources&, const Out&, VkCommandBuffer) {})
                    .image;
    addCopyLayers(g, depth, g.importBuffer("readback", readback.handle(), readback.size()), desc,
                  4);
    g.run(ctx(), allocator());

    // Layer 1's clear must not have touched layer 0 (and the other way round).
    ASSERT_EQ(g.passes().size(), 3u) << "neither layer's pass may be culled";
    const float* texels = reinterpret_cast<const float*>(mapped(readback));
    for (uint32_t layer = 0; layer < 2; ++layer) {
        size_t wrong = 0;
        for (uint32_t i = 0; i < 8 * 4; ++i)
            wrong += texels[layer * 32 + i] != values[layer];
        EXPECT_EQ(wrong, 0u) << "layer " << layer << " first texel " << texels[layer * 32];
    }
}

TEST_F(GpuGraph, SixPassesClearTheSixFacesOfACube) {
    const ImageDesc desc{
        .kind = ImageKind::Cube, .format = VK_FORMAT_R8G8B8A8_UNORM, .width = 4, .height = 4};
    Buffer readback(allocator(), 6 * 4 * 4 * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                    MemoryUsage::Readback, "cube faces readback");
    RenderGraph g;
    ImageHandle cube = g.createImage("cube", desc);
    for (uint32_t face = 0; face < 6; ++face)
        cube = g.addPass<Out>(
                    "clear face " + std::to_string(face), PassKind::Graphics,
                    [&](PassBuilder& b, Out& d) {
                        d.image = b.colorAttachment(
                            cube, AttachmentLoad::clearColor(float(face) / 5.0f, 0, 0, 1), 0, face);
                    },
                    [](const PassResources&, const Out&, VkCommandBuffer) {})
                   .image;
    addCopyLayers(g, cube, g.importBuffer("readback", readback.handle(), readback.size()), desc, 4);
    g.run(ctx(), allocator());

    const uint8_t* p = mapped(readback);
    for (uint32_t face = 0; face < 6; ++face) {
        const int want = int(std::lround(face / 5.0 * 255.0));
        size_t wrong = 0;
        for (uint32_t i = 0; i < 16; ++i)
            wrong += std::abs(int(p[(face * 16 + i) * 4]) - want) > 1;
        EXPECT_EQ(wrong, 0u) << "face " << face << " first red " << int(p[face * 64]);
    }
}

// A viewer resized every frame rebuilds its graph at a new size each time: the shared cache
// keeps at most keepExecutions generations, and a steady-state loop creates nothing.
TEST_F(GpuGraph, TransientCacheStaysBoundedAcrossResizesAndIsStableAtOneSize) {
    auto cache = std::make_shared<TransientCache>(3);
    auto frame = [&](uint32_t size) {
        RenderGraph g;
        g.useTransientCache(cache);
        ImageHandle color = g.createImage("frame color", rgba8(size, size));
        BufferHandle scratch = g.createBuffer("frame scratch", {VkDeviceSize(size) * 4});
        const Out& draw = g.addPass<Out>(
            "clear", PassKind::Graphics,
            [&](PassBuilder& b, Out& d) {
                d.image = b.colorAttachment(color, AttachmentLoad::clearColor(0, 0, 1, 1));
            },
            [](const PassResources&, const Out&, VkCommandBuffer) {});
        const Out& fill = g.addPass<Out>(
            "fill", PassKind::Transfer,
            [&](PassBuilder& b, Out& d) { d.buffer = b.write(scratch, Access::TransferDst); },
            [](const PassResources& r, const Out& d, VkCommandBuffer cmd) {
                vkCmdFillBuffer(cmd, r.buffer(d.buffer), 0, VK_WHOLE_SIZE, 0);
            });
        g.exportImage(draw.image, Access::TransferSrc);
        g.exportBuffer(fill.buffer, Access::TransferSrc);
        g.run(ctx(), allocator());
    };
    for (uint32_t i = 0; i < 10; ++i) {
        frame(16 + 4 * i);
        EXPECT_LE(cache->imageCount(), 3u) << "after size " << 16 + 4 * i;
        EXPECT_LE(cache->bufferCount(), 3u) << "after size " << 16 + 4 * i;
    }
    EXPECT_EQ(cache->createdCount(), 20u); // one image and one buffer per size

    frame(64);
    const uint64_t created = cache->createdCount();
    for (int i = 0; i < 5; ++i)
        frame(64);
    EXPECT_EQ(cache->createdCount(), created) << "a steady-state frame allocated";
    // The older sizes aged out while the one in use stayed.
    EXPECT_EQ(cache->imageCount(), 1u);
    EXPECT_EQ(cache->bufferCount(), 1u);
}
