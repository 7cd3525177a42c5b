// Graphics passes (dynamic rendering begun by the graph) and transfer passes on lavapipe,
// read back and checked, with validation and synchronization validation on.
#include "gpu_graph_fixture.h"

#include <cstring>

using namespace texel;
using namespace texel::test;

namespace {

struct ColorOut {
    ImageHandle image;
};
struct CopyOut {
    ImageHandle src;
    BufferHandle dst;
};

// Adds a transfer pass copying mip 0 of `image` into `buffer` and exports the buffer to the host.
void addCopyToBuffer(RenderGraph& g, ImageHandle image, BufferHandle buffer, uint32_t w, uint32_t h,
                     VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT) {
    const CopyOut& c = g.addPass<CopyOut>(
        "copy to readback", PassKind::Transfer,
        [&](PassBuilder& b, CopyOut& d) {
            d.src = b.transferSrc(image, Subresource::mip(0));
            d.dst = b.write(buffer, Access::TransferDst);
        },
        [=](const PassResources& r, const CopyOut& d, VkCommandBuffer cmd) {
            const VkBufferImageCopy region = copyRegion(w, h, 0, 0, aspect);
            vkCmdCopyImageToBuffer(cmd, r.image(d.src), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   r.buffer(d.dst), 1, &region);
        });
    g.exportBuffer(c.dst, Access::HostRead);
}

const uint8_t* mapped(Buffer& b) {
    b.invalidate();
    return reinterpret_cast<const uint8_t*>(b.mapped());
}

} // namespace

TEST_F(GpuGraph, ClearedTransientCopiedToExportedBuffer) {
    const uint32_t W = 16, H = 8;
    Buffer readback(allocator(), W * H * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                    "graph test readback");
    RenderGraph g;
    ImageHandle color = g.createImage("cleared color", rgba8(W, H));
    BufferHandle out = g.importBuffer("readback", readback.handle(), readback.size());
    const ColorOut& clear = g.addPass<ColorOut>(
        "clear", PassKind::Graphics,
        [&](PassBuilder& b, ColorOut& d) {
            d.image =
                b.colorAttachment(color, AttachmentLoad::clearColor(0.25f, 0.5f, 0.75f, 1.0f));
        },
        [](const PassResources&, const ColorOut&, VkCommandBuffer) {}); // the load op clears
    addCopyToBuffer(g, clear.image, out, W, H);
    g.run(ctx(), allocator());

    const uint8_t* p = mapped(readback);
    size_t wrong = 0;
    for (uint32_t i = 0; i < W * H; ++i) {
        const uint8_t want[4] = {64, 128, 191, 255}; // round(0.25*255)=64, 0.75*255=191.25
        for (int c = 0; c < 4; ++c)
            wrong += std::abs(int(p[4 * i + c]) - int(want[c])) > 1;
    }
    EXPECT_EQ(wrong, 0u) << "first texel " << int(p[0]) << "," << int(p[1]) << "," << int(p[2])
                         << "," << int(p[3]);
    EXPECT_NE(g.imageUsage(color) & VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 0u);
}

TEST_F(GpuGraph, LoadKeepsEarlierPassAndRenderingIsActiveInsideThePass) {
    // Pass 1 clears red; pass 2 loads and clears only the left half green with
    // vkCmdClearAttachments, which is valid only inside the rendering the graph began.
    const uint32_t W = 8, H = 4;
    Buffer readback(allocator(), W * H * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                    "graph test readback");
    RenderGraph g;
    ImageHandle color = g.createImage("two pass color", rgba8(W, H));
    BufferHandle out = g.importBuffer("readback", readback.handle(), readback.size());
    const ColorOut& red = g.addPass<ColorOut>(
        "clear red", PassKind::Graphics,
        [&](PassBuilder& b, ColorOut& d) {
            d.image = b.colorAttachment(color, AttachmentLoad::clearColor(1, 0, 0, 1));
        },
        [](const PassResources&, const ColorOut&, VkCommandBuffer) {});
    const ColorOut& green = g.addPass<ColorOut>(
        "left half green", PassKind::Graphics,
        [&](PassBuilder& b, ColorOut& d) {
            d.image = b.colorAttachment(red.image, AttachmentLoad::load());
        },
        [=](const PassResources& r, const ColorOut& d, VkCommandBuffer cmd) {
            const VkExtent2D e = r.extent(d.image);
            VkClearAttachment a{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
            a.clearValue.color = {{0, 1, 0, 1}};
            const VkClearRect rect{{{0, 0}, {e.width / 2, e.height}}, 0, 1};
            vkCmdClearAttachments(cmd, 1, &a, 1, &rect);
        });
    addCopyToBuffer(g, green.image, out, W, H);
    g.run(ctx(), allocator());
    EXPECT_TRUE(g.culledPasses().empty());

    const uint8_t* p = mapped(readback);
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const uint8_t* t = p + 4 * (y * W + x);
            const bool left = x < W / 2;
            EXPECT_EQ(int(t[0]), left ? 0 : 255) << x << "," << y;
            EXPECT_EQ(int(t[1]), left ? 255 : 0) << x << "," << y;
        }
}

TEST_F(GpuGraph, ExportedTransferSrcImageIsCopiedByTheCaller) {
    const uint32_t W = 4, H = 4;
    RenderGraph g;
    ImageHandle color = g.createImage("exported color", rgba8(W, H));
    const ColorOut& clear = g.addPass<ColorOut>(
        "clear", PassKind::Graphics,
        [&](PassBuilder& b, ColorOut& d) {
            d.image = b.colorAttachment(color, AttachmentLoad::clearColor(0, 0, 1, 1));
        },
        [](const PassResources&, const ColorOut&, VkCommandBuffer) {});
    g.exportImage(clear.image, Access::TransferSrc);
    g.run(ctx(), allocator());

    // The graph left the image in TRANSFER_SRC_OPTIMAL, visible to transfer reads.
    Buffer readback(allocator(), W * H * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                    "caller readback");
    ctx().submitAndWait([&](VkCommandBuffer cmd) {
        const VkBufferImageCopy region = copyRegion(W, H);
        vkCmdCopyImageToBuffer(cmd, g.physicalImage(clear.image),
                               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1, &region);
    });
    const uint8_t* p = mapped(readback);
    EXPECT_EQ(int(p[0]), 0);
    EXPECT_EQ(int(p[2]), 255);
    EXPECT_EQ(int(p[4 * (W * H - 1) + 2]), 255);
}

TEST_F(GpuGraph, DepthAttachmentClearedAndCopied) {
    const uint32_t W = 8, H = 8;
    Buffer readback(allocator(), W * H * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                    "depth readback");
    RenderGraph g;
    ImageDesc dd = rgba8(W, H);
    dd.format = VK_FORMAT_D32_SFLOAT;
    ImageHandle depth = g.createImage("depth", dd);
    BufferHandle out = g.importBuffer("readback", readback.handle(), readback.size());
    const ColorOut& pass = g.addPass<ColorOut>(
        "depth prepass", PassKind::Graphics,
        [&](PassBuilder& b, ColorOut& d) { d.image = b.depthAttachment(depth, 0.25f); },
        [](const PassResources&, const ColorOut&, VkCommandBuffer) {});
    addCopyToBuffer(g, pass.image, out, W, H, VK_IMAGE_ASPECT_DEPTH_BIT);
    g.run(ctx(), allocator());
    readback.invalidate();
    float first = 0, last = 0;
    std::memcpy(&first, readback.mapped(), 4);
    std::memcpy(&last, readback.mapped() + 4 * (W * H - 1), 4);
    EXPECT_EQ(first, 0.25f);
    EXPECT_EQ(last, 0.25f);
}

TEST_F(GpuGraph, ReexecutingReusesTransients) {
    RenderGraph g;
    ImageHandle color = g.createImage("reused", rgba8(4, 4));
    const ColorOut& clear = g.addPass<ColorOut>(
        "clear", PassKind::Graphics,
        [&](PassBuilder& b, ColorOut& d) {
            d.image = b.colorAttachment(color, AttachmentLoad::clearColor(0, 0, 0, 1));
        },
        [](const PassResources&, const ColorOut&, VkCommandBuffer) {});
    g.exportImage(clear.image, Access::SampledFragment);
    g.run(ctx(), allocator());
    const VkImage first = g.physicalImage(color);
    g.run(ctx(), allocator());
    EXPECT_EQ(g.physicalImage(color), first);
}

TEST_F(GpuGraph, UndeclaredResourceInExecuteIsAnError) {
    RenderGraph g;
    ImageHandle a = g.createImage("declared", rgba8(4, 4));
    ImageHandle b = g.createImage("not declared", rgba8(4, 4));
    const ColorOut& other = g.addPass<ColorOut>(
        "make b", PassKind::Graphics,
        [&](PassBuilder& pb, ColorOut& d) {
            d.image = pb.colorAttachment(b, AttachmentLoad::clearColor(0, 0, 0, 1));
        },
        [](const PassResources&, const ColorOut&, VkCommandBuffer) {});
    const ColorOut& pass = g.addPass<ColorOut>(
        "sneaky", PassKind::Graphics,
        [&](PassBuilder& pb, ColorOut& d) {
            d.image = pb.colorAttachment(a, AttachmentLoad::clearColor(0, 0, 0, 1));
        },
        [&](const PassResources& r, const ColorOut&, VkCommandBuffer) {
            (void)r.image(other.image);
        });
    g.exportImage(pass.image, Access::SampledFragment);
    g.exportImage(other.image, Access::SampledFragment);
    try {
        g.run(ctx(), allocator());
        ADD_FAILURE() << "expected an Error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("sneaky"), std::string::npos) << m;
        EXPECT_NE(m.find("not declared"), std::string::npos) << m;
    }
    vkDeviceWaitIdle(ctx().device());
    ctx().validationLog().clear(); // the aborted recording is not what this test checks
}
