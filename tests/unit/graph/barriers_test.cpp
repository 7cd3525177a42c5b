// The exact barrier lists compile() derives for small graphs.
#include "barrier_expect.h"

using namespace texel;
using namespace texel::test;

// (a) color attachment write -> sampled in fragment -> exported TransferSrc.
TEST(GraphBarriers, ColorThenSampledThenExportedTransferSrc) {
    RenderGraph g;
    ImageHandle scene = g.createImage("scene", colorDesc());
    ImageHandle out = g.createImage("out", colorDesc());
    const Out& draw = pass(g, "draw", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        o.image = b.colorAttachment(scene, AttachmentLoad::clearColor(0, 0, 0, 1));
    });
    const Out& post = pass(g, "post", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        b.sample(draw.image, VK_SHADER_STAGE_FRAGMENT_BIT);
        o.image = b.colorAttachment(out);
    });
    g.exportImage(draw.image, Access::TransferSrc);
    g.exportImage(post.image, Access::SampledFragment);
    g.compile();
    ASSERT_EQ(g.passes().size(), 2u);
    expectBarriers(g.barriersBefore(0),
                   {{"scene", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L}}, "draw");
    expectBarriers(g.barriersBefore(1),
                   {{"scene", 0, 1, COLOR_OUT, COLOR_W, COLOR_L, FRAG, SAMPLED, READ_ONLY},
                    {"out", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L}},
                   "post");
    // After the fragment read, moving to TRANSFER_SRC is write-after-read: execution only.
    expectBarriers(g.finalBarriers(),
                   {{"scene", 0, 1, FRAG, NONE_A, READ_ONLY, TRANSFER, T_READ, T_SRC},
                    {"out", 0, 1, COLOR_OUT, COLOR_W, COLOR_L, FRAG, SAMPLED, READ_ONLY}},
                   "exports");
}

// (b) mip chain: level 0 uploaded, then each pass reads level i and writes level i+1.
TEST(GraphBarriers, MipChainTouchesOnlyTheRightLevels) {
    RenderGraph g;
    ImageHandle tex = g.createImage("tex", colorDesc(64, 4));
    const Out& upload = pass(g, "upload", PassKind::Transfer, [&](PassBuilder& b, Out& o) {
        o.image = b.transferDst(tex, Subresource::mip(0));
    });
    ImageHandle h = upload.image;
    for (uint32_t i = 0; i < 3; ++i) {
        h = pass(g, "down" + std::to_string(i), PassKind::Compute, [&](PassBuilder& b, Out& o) {
                b.sample(h, VK_SHADER_STAGE_COMPUTE_BIT, Subresource::mip(i));
                o.image = b.storageWrite(h, Subresource::mip(i + 1));
            }).image;
    }
    g.exportImage(h, Access::SampledFragment);
    g.compile();
    ASSERT_EQ(g.passes().size(), 4u);
    expectBarriers(g.barriersBefore(0),
                   {{"tex", 0, 1, NONE_S, NONE_A, UNDEF, TRANSFER, T_WRITE, T_DST}}, "upload");
    expectBarriers(g.barriersBefore(1),
                   {{"tex", 0, 1, TRANSFER, T_WRITE, T_DST, COMPUTE, SAMPLED, READ_ONLY},
                    {"tex", 1, 1, NONE_S, NONE_A, UNDEF, COMPUTE, S_WRITE, GENERAL}},
                   "down0");
    for (uint32_t i = 1; i < 3; ++i)
        expectBarriers(g.barriersBefore(i + 1),
                       {{"tex", i, 1, COMPUTE, S_WRITE, GENERAL, COMPUTE, SAMPLED, READ_ONLY},
                        {"tex", i + 1, 1, NONE_S, NONE_A, UNDEF, COMPUTE, S_WRITE, GENERAL}},
                       "down" + std::to_string(i));
    // Levels 0..2 were read by compute after their transitions: make them visible to fragment
    // (one merged barrier); level 3 was written and still needs its transition.
    expectBarriers(g.finalBarriers(),
                   {{"tex", 0, 3, COMPUTE, NONE_A, READ_ONLY, FRAG, SAMPLED, READ_ONLY},
                    {"tex", 3, 1, COMPUTE, S_WRITE, GENERAL, FRAG, SAMPLED, READ_ONLY}},
                   "exports");
    EXPECT_EQ(g.lifetime(tex).first, 0u);
    EXPECT_EQ(g.lifetime(tex).last, 3u);
}

TEST(GraphBarriers, MipChainWithStorageReadsKeepsGeneralLayout) {
    RenderGraph g;
    ImageHandle tex = g.createImage("tex", colorDesc(16, 3));
    ImageHandle h = pass(g, "upload", PassKind::Transfer, [&](PassBuilder& b, Out& o) {
                        o.image = b.transferDst(tex, Subresource::mip(0));
                    }).image;
    for (uint32_t i = 0; i < 2; ++i) {
        h = pass(g, "down" + std::to_string(i), PassKind::Compute, [&](PassBuilder& b, Out& o) {
                b.storageRead(h, Subresource::mip(i));
                o.image = b.storageWrite(h, Subresource::mip(i + 1));
            }).image;
    }
    g.exportImage(h, Access::TransferSrc);
    g.compile();
    expectBarriers(g.barriersBefore(1),
                   {{"tex", 0, 1, TRANSFER, T_WRITE, T_DST, COMPUTE, S_READ, GENERAL},
                    {"tex", 1, 1, NONE_S, NONE_A, UNDEF, COMPUTE, S_WRITE, GENERAL}},
                   "down0");
    // Same layout, read after write: a memory barrier without a transition.
    expectBarriers(g.barriersBefore(2),
                   {{"tex", 1, 1, COMPUTE, S_WRITE, GENERAL, COMPUTE, S_READ, GENERAL},
                    {"tex", 2, 1, NONE_S, NONE_A, UNDEF, COMPUTE, S_WRITE, GENERAL}},
                   "down1");
    expectBarriers(g.finalBarriers(),
                   {{"tex", 0, 2, COMPUTE, NONE_A, GENERAL, TRANSFER, T_READ, T_SRC},
                    {"tex", 2, 1, COMPUTE, S_WRITE, GENERAL, TRANSFER, T_READ, T_SRC}},
                   "exports");
}

// (c) read-after-read needs no barrier; write-after-read is an execution dependency.
TEST(GraphBarriers, ReadAfterReadNoBarrierWriteAfterReadExecutionOnly) {
    RenderGraph g;
    ImageHandle img = g.createImage("img", colorDesc());
    ImageHandle v1 = pass(g, "write", PassKind::Compute, [&](PassBuilder& b, Out& o) {
                         o.image = b.storageWrite(img);
                     }).image;
    pass(g, "read1", PassKind::Compute, [&](PassBuilder& b, Out&) {
        b.storageRead(v1);
        b.sideEffect();
    });
    pass(g, "read2", PassKind::Compute, [&](PassBuilder& b, Out&) {
        b.storageRead(v1);
        b.sideEffect();
    });
    ImageHandle v2 = pass(g, "overwrite", PassKind::Compute, [&](PassBuilder& b, Out& o) {
                         o.image = b.storageWrite(v1);
                     }).image;
    g.exportImage(v2, Access::StorageReadCompute);
    g.compile();
    ASSERT_EQ(g.passes().size(), 4u);
    expectBarriers(g.barriersBefore(1),
                   {{"img", 0, 1, COMPUTE, S_WRITE, GENERAL, COMPUTE, S_READ, GENERAL}}, "read1");
    expectBarriers(g.barriersBefore(2), {}, "read2");
    expectBarriers(g.barriersBefore(3),
                   {{"img", 0, 1, COMPUTE, NONE_A, GENERAL, COMPUTE, S_WRITE, GENERAL}},
                   "overwrite");
    expectBarriers(g.finalBarriers(),
                   {{"img", 0, 1, COMPUTE, S_WRITE, GENERAL, COMPUTE, S_READ, GENERAL}}, "exports");
}

TEST(GraphBarriers, BufferReadersAccumulateAndLaterWriteWaitsForAll) {
    RenderGraph g;
    BufferHandle buf = g.createBuffer("vertices", {1024});
    BufferHandle v1 = pass(g, "fill", PassKind::Transfer, [&](PassBuilder& b, Out& o) {
                          o.buffer = b.write(buf, Access::TransferDst);
                      }).buffer;
    for (const char* name : {"draw", "draw again"})
        pass(g, name, PassKind::Graphics, [&](PassBuilder& b, Out&) {
            b.read(v1, Access::VertexBuffer);
            b.sideEffect();
        });
    pass(g, "cull", PassKind::Compute, [&](PassBuilder& b, Out&) {
        b.read(v1, Access::StorageBufferReadCompute);
        b.sideEffect();
    });
    BufferHandle v2 = pass(g, "refill", PassKind::Transfer, [&](PassBuilder& b, Out& o) {
                          o.buffer = b.write(v1, Access::TransferDst);
                      }).buffer;
    g.exportBuffer(v2, Access::HostRead);
    g.compile();
    ASSERT_EQ(g.passes().size(), 5u);
    const auto VERTEX_IN = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT;
    const auto V_READ = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
    expectBarriers(g.barriersBefore(0), {}, "fill"); // fresh buffer: nothing to wait for
    expectBarriers(g.barriersBefore(1),
                   {{"vertices", 0, 1, TRANSFER, T_WRITE, UNDEF, VERTEX_IN, V_READ, UNDEF}},
                   "draw");
    expectBarriers(g.barriersBefore(2), {}, "draw again");
    // A reader in another stage still needs the write made visible to it.
    expectBarriers(g.barriersBefore(3),
                   {{"vertices", 0, 1, TRANSFER, T_WRITE, UNDEF, COMPUTE, S_READ, UNDEF}}, "cull");
    expectBarriers(
        g.barriersBefore(4),
        {{"vertices", 0, 1, VERTEX_IN | COMPUTE, NONE_A, UNDEF, TRANSFER, T_WRITE, UNDEF}},
        "refill");
    expectBarriers(g.finalBarriers(),
                   {{"vertices", 0, 1, TRANSFER, T_WRITE, UNDEF, VK_PIPELINE_STAGE_2_HOST_BIT,
                     VK_ACCESS_2_HOST_READ_BIT, UNDEF}},
                   "exports");
}

TEST(GraphBarriers, ImportedTextureAlreadySampledNeedsNoBarrier) {
    RenderGraph g;
    ExternalImage ext;
    ext.image = reinterpret_cast<VkImage>(uintptr_t(0x1234));
    ext.desc = colorDesc(32, 1);
    ext.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    ImageHandle tex = g.importImage("texture", ext, ImageState::after(Access::SampledFragment));
    ImageHandle target = g.createImage("target", colorDesc());
    ImageHandle out = pass(g, "draw", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                          b.sample(tex);
                          o.image = b.colorAttachment(target);
                      }).image;
    g.exportImage(out, Access::TransferSrc);
    g.compile();
    expectBarriers(g.barriersBefore(0),
                   {{"target", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L}}, "draw");
}

TEST(GraphBarriers, DepthAttachmentAndPresent) {
    RenderGraph g;
    ExternalImage swap;
    swap.image = reinterpret_cast<VkImage>(uintptr_t(0x99));
    swap.desc = colorDesc(32, 1);
    swap.desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    ImageHandle back = g.importImage("swapchain", swap);
    ImageDesc dd = colorDesc(32, 1);
    dd.format = VK_FORMAT_D32_SFLOAT;
    ImageHandle depth = g.createImage("depth", dd);
    ImageHandle out = pass(g, "forward", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                          o.image = b.colorAttachment(back, AttachmentLoad::clearColor(0, 0, 0, 1));
                          (void)b.depthAttachment(depth, 1.0f);
                      }).image;
    g.exportImage(out, Access::Present);
    g.compile();
    const auto TESTS =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const auto DEPTH_RW = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    expectBarriers(g.barriersBefore(0),
                   {{"swapchain", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L},
                    {"depth", 0, 1, NONE_S, NONE_A, UNDEF, TESTS, DEPTH_RW,
                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL}},
                   "forward");
    expectBarriers(g.finalBarriers(),
                   {{"swapchain", 0, 1, COLOR_OUT, COLOR_W, COLOR_L, NONE_S, NONE_A,
                     VK_IMAGE_LAYOUT_PRESENT_SRC_KHR}},
                   "exports");
    // The depth buffer is not exported: its pass is kept through the color output only.
    EXPECT_EQ(g.lifetime(depth).first, 0u);
}
