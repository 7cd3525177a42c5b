// Which graphics passes draw inside the rendering of the pass before them (rendering_merge.h):
// the same attachments, all loaded, and no barrier but attachment-after-attachment ones.
#include "engine/graph/rendering_merge.h"
#include "graph_test_util.h"

using namespace texel;
using namespace texel::test;

namespace {

struct Frame {
    ImageHandle color, depth;
};

ImageDesc depthDesc() {
    ImageDesc d = colorDesc();
    d.format = VK_FORMAT_D32_SFLOAT;
    return d;
}

bool merged(const RenderGraph& g, const std::string& name) {
    const int i = passIndex(g, name);
    EXPECT_GT(i, 0) << g.dump();
    return i > 0 && drawsInRenderingOf(g.passes()[size_t(i) - 1], g.passes()[size_t(i)]);
}

} // namespace

TEST(RenderingMerge, APassLoadingTheSameAttachmentsDrawsInTheRenderingBefore) {
    RenderGraph g;
    ImageHandle color = g.createImage("color", colorDesc()),
                depth = g.createImage("depth", depthDesc());
    Frame f = g.addPass<Frame>("scene", PassKind::Graphics,
                               [&](PassBuilder& b, Frame& d) {
                                   d.color = b.colorAttachment(
                                       color, AttachmentLoad::clearColor(0, 0, 0, 1));
                                   d.depth = b.depthAttachment(depth);
                               },
                               noExecute());
    const Frame& overlay = g.addPass<Frame>(
        "overlay", PassKind::Graphics,
        [&](PassBuilder& b, Frame& d) {
            d.color = b.colorAttachment(f.color, AttachmentLoad::load());
            d.depth = b.depthAttachment(f.depth, AttachmentLoad::load());
        },
        noExecute());
    g.exportImage(overlay.color, Access::Present);
    g.compile();
    // The graph derives the attachment barrier, and the execute step leaves it out.
    EXPECT_FALSE(g.passes()[1].barriers.empty()) << g.dump();
    EXPECT_TRUE(merged(g, "overlay"));
    EXPECT_NE(g.dump().find("draws in the rendering of pass 0"), std::string::npos) << g.dump();
}

TEST(RenderingMerge, OtherAttachmentsAClearOrASampledImageGetARenderingOfTheirOwn) {
    // Colour only after colour and depth: another attachment set (and pipeline formats).
    {
        RenderGraph g;
        ImageHandle color = g.createImage("color", colorDesc()),
                    depth = g.createImage("depth", depthDesc());
        Frame f = g.addPass<Frame>("scene", PassKind::Graphics,
                                   [&](PassBuilder& b, Frame& d) {
                                       d.color = b.colorAttachment(color);
                                       d.depth = b.depthAttachment(depth);
                                   },
                                   noExecute());
        const Out& o = pass(g, "colour only", PassKind::Graphics, [&](PassBuilder& b, Out& d) {
            d.image = b.colorAttachment(f.color, AttachmentLoad::load());
        });
        g.exportImage(o.image, Access::Present);
        g.compile();
        EXPECT_FALSE(merged(g, "colour only"));
    }
    // A clear of the same attachment.
    {
        RenderGraph g;
        ImageHandle color = g.createImage("color", colorDesc());
        // A side effect, or the graph culls what the clear overwrites.
        const Out& a = pass(g, "first", PassKind::Graphics, [&](PassBuilder& b, Out& d) {
            d.image = b.colorAttachment(color);
            b.sideEffect();
        });
        const Out& o = pass(g, "clears", PassKind::Graphics, [&](PassBuilder& b, Out& d) {
            d.image = b.colorAttachment(a.image, AttachmentLoad::clearColor(1, 0, 0, 1));
        });
        g.exportImage(o.image, Access::Present);
        g.compile();
        EXPECT_FALSE(merged(g, "clears"));
    }
    // A pass sampling an image an earlier pass rendered: its barrier changes a layout.
    {
        RenderGraph g;
        ImageHandle color = g.createImage("color", colorDesc()),
                    shadow = g.createImage("shadow", colorDesc());
        const Out& s = pass(g, "shadow", PassKind::Graphics,
                            [&](PassBuilder& b, Out& d) { d.image = b.colorAttachment(shadow); });
        const Out& a = pass(g, "first", PassKind::Graphics,
                            [&](PassBuilder& b, Out& d) { d.image = b.colorAttachment(color); });
        const Out& o = pass(g, "samples", PassKind::Graphics, [&](PassBuilder& b, Out& d) {
            b.sample(s.image);
            d.image = b.colorAttachment(a.image, AttachmentLoad::load());
        });
        g.exportImage(o.image, Access::Present);
        g.compile();
        ASSERT_EQ(passIndex(g, "samples"), 2) << g.dump();
        EXPECT_FALSE(merged(g, "samples"));
    }
    // A compute pass in between.
    {
        RenderGraph g;
        ImageHandle color = g.createImage("color", colorDesc());
        BufferHandle buf = g.createBuffer("counts", {256});
        const Out& a = pass(g, "first", PassKind::Graphics,
                            [&](PassBuilder& b, Out& d) { d.image = b.colorAttachment(color); });
        const Out& c = pass(g, "compute", PassKind::Compute, [&](PassBuilder& b, Out& d) {
            d.buffer = b.write(buf, Access::StorageBufferWriteCompute);
        });
        const Out& o = pass(g, "after compute", PassKind::Graphics, [&](PassBuilder& b, Out& d) {
            b.read(c.buffer, Access::VertexBuffer);
            d.image = b.colorAttachment(a.image, AttachmentLoad::load());
        });
        g.exportImage(o.image, Access::Present);
        g.compile();
        EXPECT_FALSE(merged(g, "after compute"));
    }
}
