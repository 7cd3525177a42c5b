// The usage table, transient usage flags, and the debug views.
#include "graph_test_util.h"

using namespace texel;
using namespace texel::test;

TEST(GraphUsage, TableRowsAreConsistent) {
    for (int i = 0; i < int(Access::Count); ++i) {
        const AccessInfo& info = accessInfo(Access(i));
        SCOPED_TRACE(info.name);
        EXPECT_TRUE(info.images || info.buffers);
        EXPECT_EQ(info.writes, writeBits(info.access) != 0);
        if (info.images && Access(i) != Access::Present) {
            EXPECT_NE(info.layout, VK_IMAGE_LAYOUT_UNDEFINED);
        }
    }
    EXPECT_EQ(accessInfo(Access::SampledFragment).layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(accessInfo(Access::StorageWriteCompute).imageUsage,
              VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT));
    EXPECT_EQ(accessInfo(Access::IndexBuffer).bufferUsage,
              VkBufferUsageFlags(VK_BUFFER_USAGE_INDEX_BUFFER_BIT));
    EXPECT_EQ(accessInfo(Access::Present).layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

TEST(GraphUsage, TransientUsageIsUnionOfAccesses) {
    RenderGraph g;
    ImageDesc d = colorDesc();
    d.usage = VK_IMAGE_USAGE_STORAGE_BIT; // OR-ed in
    ImageHandle img = g.createImage("img", d);
    ImageHandle other = g.createImage("other", colorDesc());
    BufferHandle buf = g.createBuffer("buf", {256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT});
    ImageHandle v1 = pass(g, "draw", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                         o.image = b.colorAttachment(img);
                     }).image;
    const Out& post = pass(g, "post", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        b.sample(v1);
        o.image = b.colorAttachment(other);
        o.buffer = b.write(buf, Access::TransferDst);
    });
    pass(g, "use buf", PassKind::Graphics, [&](PassBuilder& b, Out&) {
        b.read(post.buffer, Access::VertexBuffer);
        b.sideEffect();
    });
    g.exportImage(v1, Access::TransferSrc);
    g.exportImage(post.image, Access::SampledFragment);
    g.compile();
    EXPECT_EQ(g.imageUsage(img),
              VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
    EXPECT_EQ(g.imageUsage(other),
              VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT));
    EXPECT_EQ(g.bufferUsage(buf), VkBufferUsageFlags(VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
                                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT));
}

TEST(GraphUsage, FullMipChainAndCubeLayersAreResolved) {
    RenderGraph g;
    ImageDesc d = colorDesc(256, 0);
    ImageHandle chain = g.createImage("chain", d);
    d.kind = ImageKind::Cube;
    d.mipLevels = 1;
    ImageHandle cube = g.createImage("cube", d);
    EXPECT_EQ(g.imageDesc(chain).mipLevels, 9u);
    EXPECT_EQ(g.imageDesc(cube).layers, 6u);
}

TEST(GraphDump, ContainsPassesCulledBarriersAndLifetimes) {
    RenderGraph g;
    ImageHandle a = g.createImage("albedo", colorDesc());
    ImageHandle junk = g.createImage("junk", colorDesc());
    ImageHandle v = pass(g, "gbuffer", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                        o.image = b.colorAttachment(a, AttachmentLoad::clearColor(0, 0, 0, 0));
                    }).image;
    pass(g, "unused pass", PassKind::Graphics,
         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(junk); });
    g.exportImage(v, Access::SampledFragment);
    g.compile();
    const std::string text = g.dump();
    for (const char* s :
         {"gbuffer", "culled 'unused pass'", "albedo", "v0->v1", "ColorAttachment", "(clear)",
          "barrier albedo", "final barrier", "passes 0..0", "exported as SampledFragment"})
        EXPECT_NE(text.find(s), std::string::npos) << "missing '" << s << "' in:\n" << text;
    const std::string dot = g.graphviz();
    EXPECT_NE(dot.find("digraph"), std::string::npos);
    EXPECT_NE(dot.find("gbuffer"), std::string::npos);
    EXPECT_NE(dot.find("style=dashed"), std::string::npos);
}
