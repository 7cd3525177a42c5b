// Culling starts from sinks (exported resources, sideEffect) and keeps what feeds them.
#include "graph_test_util.h"

using namespace texel;
using namespace texel::test;

TEST(GraphCulling, PassWritingUnexportedResourceIsCulled) {
    RenderGraph g;
    ImageHandle kept = g.createImage("kept", colorDesc());
    ImageHandle unused = g.createImage("unused", colorDesc());
    const Out& a = pass(g, "draw kept", PassKind::Graphics,
                        [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(kept); });
    pass(g, "draw unused", PassKind::Graphics,
         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(unused); });
    g.exportImage(a.image, Access::TransferSrc);
    g.compile();
    ASSERT_EQ(g.passes().size(), 1u);
    EXPECT_EQ(g.passes()[0].name, "draw kept");
    ASSERT_EQ(g.culledPasses().size(), 1u);
    EXPECT_EQ(g.culledPasses()[0], "draw unused");
    EXPECT_FALSE(g.lifetime(unused).used());
}

TEST(GraphCulling, SideEffectKeepsPass) {
    RenderGraph g;
    ImageHandle img = g.createImage("scratch", colorDesc());
    pass(g, "debug readback", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        o.image = b.colorAttachment(img);
        b.sideEffect();
    });
    g.compile();
    ASSERT_EQ(g.passes().size(), 1u);
    EXPECT_TRUE(g.passes()[0].sideEffect);
    EXPECT_TRUE(g.culledPasses().empty());
}

TEST(GraphCulling, ChainFeedingSinkIsKeptAndBranchIsCulled) {
    RenderGraph g;
    ImageHandle a = g.createImage("a", colorDesc());
    ImageHandle b = g.createImage("b", colorDesc());
    ImageHandle c = g.createImage("c", colorDesc());
    ImageHandle side = g.createImage("side", colorDesc());
    const Out& pa = pass(g, "A", PassKind::Graphics,
                         [&](PassBuilder& pb, Out& o) { o.image = pb.colorAttachment(a); });
    const Out& pb = pass(g, "B", PassKind::Graphics, [&](PassBuilder& bld, Out& o) {
        bld.sample(pa.image);
        o.image = bld.colorAttachment(b);
    });
    pass(g, "Side", PassKind::Graphics, [&](PassBuilder& bld, Out& o) {
        bld.sample(pa.image); // reads the chain but feeds nothing exported
        o.image = bld.colorAttachment(side);
    });
    const Out& pc = pass(g, "C", PassKind::Compute, [&](PassBuilder& bld, Out& o) {
        bld.sample(pb.image, VK_SHADER_STAGE_COMPUTE_BIT);
        o.image = bld.storageWrite(c);
    });
    g.exportImage(pc.image, Access::SampledFragment);
    g.compile();
    ASSERT_EQ(g.passes().size(), 3u);
    EXPECT_EQ(g.passes()[0].name, "A");
    EXPECT_EQ(g.passes()[1].name, "B");
    EXPECT_EQ(g.passes()[2].name, "C");
    EXPECT_EQ(g.culledPasses(), std::vector<std::string>{"Side"});
}

TEST(GraphCulling, PartialWriteKeepsEarlierWriterOfOtherMips) {
    // Writing mip 1 does not replace mip 0, so the pass that wrote mip 0 stays.
    RenderGraph g;
    ImageHandle img = g.createImage("chain", colorDesc(64, 2));
    const Out& w0 = pass(g, "write mip 0", PassKind::Transfer, [&](PassBuilder& b, Out& o) {
        o.image = b.transferDst(img, Subresource::mip(0));
    });
    const Out& w1 = pass(g, "write mip 1", PassKind::Compute, [&](PassBuilder& b, Out& o) {
        o.image = b.storageWrite(w0.image, Subresource::mip(1));
    });
    g.exportImage(w1.image, Access::SampledFragment);
    g.compile();
    EXPECT_EQ(g.passes().size(), 2u);
}

TEST(GraphCulling, FullOverwriteCullsEarlierWriter) {
    RenderGraph g;
    ImageHandle img = g.createImage("img", colorDesc());
    const Out& first = pass(g, "first", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        o.image = b.colorAttachment(img, AttachmentLoad::clearColor(0, 0, 0, 1));
    });
    const Out& second = pass(g, "second", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        o.image = b.colorAttachment(first.image, AttachmentLoad::clearColor(1, 1, 1, 1));
    });
    const Out& third = pass(g, "third (loads)", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        o.image = b.colorAttachment(second.image, AttachmentLoad::load());
    });
    g.exportImage(third.image, Access::TransferSrc);
    g.compile();
    EXPECT_EQ(g.culledPasses(), std::vector<std::string>{"first"});
    EXPECT_EQ(passIndex(g, "second"), 0);
    EXPECT_EQ(passIndex(g, "third (loads)"), 1);
}

TEST(GraphCulling, OrderIsDeclarationOrderOfKeptPasses) {
    RenderGraph g;
    std::vector<ImageHandle> imgs;
    for (int i = 0; i < 4; ++i)
        imgs.push_back(g.createImage("img" + std::to_string(i), colorDesc()));
    const Out& p0 = pass(g, "p0", PassKind::Graphics,
                         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(imgs[0]); });
    pass(g, "culled", PassKind::Graphics,
         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(imgs[1]); });
    const Out& p2 = pass(g, "p2", PassKind::Graphics,
                         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(imgs[2]); });
    const Out& p3 = pass(g, "p3", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        b.sample(p2.image);
        b.sample(p0.image);
        o.image = b.colorAttachment(imgs[3]);
    });
    g.exportImage(p3.image, Access::SampledFragment);
    g.compile();
    ASSERT_EQ(g.passes().size(), 3u);
    EXPECT_EQ(g.passes()[0].name, "p0");
    EXPECT_EQ(g.passes()[0].declIndex, 0u);
    EXPECT_EQ(g.passes()[1].name, "p2");
    EXPECT_EQ(g.passes()[1].declIndex, 2u);
    EXPECT_EQ(g.passes()[2].name, "p3");
    // Lifetimes are in compiled-pass indices.
    EXPECT_EQ(g.lifetime(imgs[0]).first, 0u);
    EXPECT_EQ(g.lifetime(imgs[0]).last, 2u);
    EXPECT_EQ(g.lifetime(imgs[2]).first, 1u);
    EXPECT_EQ(g.lifetime(imgs[3]).first, 2u);
}
