// Handles are versioned: a write returns the next version and the old handle goes stale.
#include "graph_test_util.h"

using namespace texel;
using namespace texel::test;

TEST(GraphVersioning, WriteReturnsNextVersionReadReturnsSame) {
    RenderGraph g;
    ImageHandle img = g.createImage("img", colorDesc());
    EXPECT_EQ(img.version, 0u);
    ImageHandle read{}, written{};
    pass(g, "p", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        o.image = b.colorAttachment(img);
        written = o.image;
    });
    pass(g, "q", PassKind::Graphics, [&](PassBuilder& b, Out&) { read = b.sample(written); });
    EXPECT_EQ(written.index, img.index);
    EXPECT_EQ(written.version, 1u);
    EXPECT_EQ(read, written);
}

TEST(GraphVersioning, StaleReadNamesPassResourceAndVersions) {
    RenderGraph g;
    ImageHandle img = g.createImage("hdr", colorDesc());
    pass(g, "lighting", PassKind::Graphics,
         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(img); });
    pass(g, "bloom", PassKind::Graphics, [&](PassBuilder& b, Out&) { b.sample(img); }); // v0: stale
    expectError([&] { g.compile(); }, {"bloom", "hdr", "v0", "v1", "lighting"});
}

TEST(GraphVersioning, SecondWriterOfOneVersionNamesBothPasses) {
    RenderGraph g;
    ImageHandle img = g.createImage("color", colorDesc());
    pass(g, "first writer", PassKind::Graphics,
         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(img); });
    pass(g, "second writer", PassKind::Compute,
         [&](PassBuilder& b, Out& o) { o.image = b.storageWrite(img); });
    expectError([&] { g.compile(); }, {"first writer", "second writer", "color", "v0"});
}

TEST(GraphVersioning, HandleFromAnotherGraphIsAnError) {
    RenderGraph other;
    ImageHandle foreign = other.createImage("foreign", colorDesc());
    RenderGraph g;
    g.createImage("mine", colorDesc());
    pass(g, "user", PassKind::Graphics, [&](PassBuilder& b, Out&) { b.sample(foreign); });
    expectError([&] { g.compile(); }, {"user", "another RenderGraph"});
}

TEST(GraphVersioning, OutOfRangeAndInvalidHandles) {
    {
        RenderGraph g;
        ImageHandle img = g.createImage("img", colorDesc());
        ImageHandle bad{img.index + 5, 0, img.graph};
        pass(g, "p", PassKind::Graphics, [&](PassBuilder& b, Out&) { b.sample(bad); });
        expectError([&] { g.compile(); }, {"'p'", "index 5", "1 images"});
    }
    {
        RenderGraph g;
        pass(g, "p", PassKind::Graphics, [&](PassBuilder& b, Out&) { b.sample(ImageHandle{}); });
        expectError([&] { g.compile(); }, {"'p'", "invalid"});
    }
}

TEST(GraphVersioning, ReadingOwnWriteInSamePassIsReported) {
    RenderGraph g;
    ImageHandle img = g.createImage("img", colorDesc());
    pass(g, "self", PassKind::Compute, [&](PassBuilder& b, Out& o) {
        o.image = b.storageWrite(img);
        b.storageRead(o.image);
    });
    expectError([&] { g.compile(); }, {"self", "img", "v1", "writes itself"});
}

TEST(GraphVersioning, WrongKindOfAccessAndSubresourceRange) {
    {
        RenderGraph g;
        ImageHandle img = g.createImage("img", colorDesc());
        pass(g, "p", PassKind::Graphics,
             [&](PassBuilder& b, Out&) { b.read(img, Access::VertexBuffer); });
        expectError([&] { g.compile(); }, {"'p'", "img", "VertexBuffer", "buffer-only"});
    }
    {
        RenderGraph g;
        ImageHandle img = g.createImage("img", colorDesc(64, 3));
        pass(g, "p", PassKind::Compute,
             [&](PassBuilder& b, Out&) { b.storageRead(img, Subresource::mip(3)); });
        expectError([&] { g.compile(); }, {"'p'", "img", "3 mips"});
    }
    {
        RenderGraph g;
        ImageHandle img = g.createImage("img", colorDesc());
        pass(g, "p", PassKind::Graphics,
             [&](PassBuilder& b, Out&) { b.read(img, Access::TransferDst); });
        expectError([&] { g.compile(); }, {"'p'", "img", "TransferDst", "write()"});
    }
}

TEST(GraphVersioning, ConflictingLayoutsInOnePass) {
    RenderGraph g;
    ImageHandle img = g.createImage("feedback", colorDesc());
    pass(g, "loop", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
        b.sample(img);
        o.image = b.colorAttachment(img);
    });
    expectError([&] { g.compile(); }, {"loop", "feedback", "SampledFragment", "ColorAttachment"});
}

TEST(GraphVersioning, ExportedTransientNeverWritten) {
    RenderGraph g;
    ImageHandle img = g.createImage("empty", colorDesc());
    g.exportImage(img, Access::TransferSrc);
    expectError([&] { g.compile(); }, {"empty", "no pass writes"});
}

TEST(GraphVersioning, AttachmentInComputePassIsAnError) {
    RenderGraph g;
    ImageHandle img = g.createImage("target", colorDesc());
    pass(g, "not graphics", PassKind::Compute,
         [&](PassBuilder& b, Out& o) { o.image = b.colorAttachment(img); });
    expectError([&] { g.compile(); }, {"not graphics", "target", "attachment"});
}

TEST(GraphVersioning, QueriesBeforeCompileAreErrors) {
    RenderGraph g;
    expectError([&] { (void)g.passes(); }, {"compile()"});
}

namespace texel {
namespace {

TEST(GraphVersioning, ImportedImageWithoutTheNeededUsageIsAnErrorNamingPassAndImage) {
    RenderGraph g;
    ExternalImage ext;
    ext.image = reinterpret_cast<VkImage>(uintptr_t(0x42));
    ext.desc = colorDesc(16, 1);
    ext.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT; // no TRANSFER_DST
    ImageHandle tex = g.importImage("texture", ext);
    struct Data {
        ImageHandle image;
    };
    const Data& d = g.addPass<Data>(
        "upload", PassKind::Transfer,
        [&](PassBuilder& b, Data& data) { data.image = b.write(tex, Access::TransferDst); },
        [](const PassResources&, const Data&, VkCommandBuffer) {});
    g.exportImage(d.image, Access::SampledFragment);
    try {
        g.compile();
        FAIL() << "compile() accepted a TransferDst write to an image without TRANSFER_DST usage";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("'upload'"), std::string::npos) << m;
        EXPECT_NE(m.find("'texture'"), std::string::npos) << m;
        EXPECT_NE(m.find("TransferDst"), std::string::npos) << m;
    }
}

} // namespace
} // namespace texel
