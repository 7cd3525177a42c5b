// Barriers for the tessellation and geometry stages, for rendering into single layers of an
// array or cube, and for read-only depth.
#include "barrier_expect.h"

using namespace texel;
using namespace texel::test;

namespace {

constexpr auto TCS = VK_PIPELINE_STAGE_2_TESSELLATION_CONTROL_SHADER_BIT;
constexpr auto TES = VK_PIPELINE_STAGE_2_TESSELLATION_EVALUATION_SHADER_BIT;
constexpr auto GEOM = VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT;
constexpr auto GRAPHICS_SHADERS =
    VK_PIPELINE_STAGE_2_PRE_RASTERIZATION_SHADERS_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr auto TESTS =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr auto DEPTH_R = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
constexpr auto DEPTH_W = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
constexpr auto DEPTH_L = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
constexpr auto DEPTH_RO = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;

ImageDesc depthArray(uint32_t layers) {
    ImageDesc d = colorDesc(32, 1);
    d.kind = ImageKind::Array2D;
    d.format = VK_FORMAT_D32_SFLOAT;
    d.layers = layers;
    return d;
}

} // namespace

TEST(GraphStages, TableRowsAreWhereTheirNamesSay) {
    // The table is indexed by the enum: a row inserted in one and not the other shifts names.
    EXPECT_STREQ(accessName(Access::SampledTessellationControl), "SampledTessellationControl");
    EXPECT_STREQ(accessName(Access::SampledTessellationEvaluation),
                 "SampledTessellationEvaluation");
    EXPECT_STREQ(accessName(Access::SampledGeometry), "SampledGeometry");
    EXPECT_STREQ(accessName(Access::StorageReadGraphics), "StorageReadGraphics");
    EXPECT_STREQ(accessName(Access::Present), "Present");
    EXPECT_EQ(accessInfo(Access::SampledGeometry).stage, GEOM);
    // Storage buffers read "from graphics" cover tessellation and geometry through
    // PRE_RASTERIZATION_SHADERS.
    EXPECT_EQ(accessInfo(Access::StorageBufferReadGraphics).stage, GRAPHICS_SHADERS);
}

// A height map written by compute, displaced in the tessellation evaluation shader and read
// again in the geometry shader: one barrier, to exactly those two stages.
TEST(GraphStages, SampledInTessellationAndGeometryWaitsForTheComputeWrite) {
    RenderGraph g;
    ImageHandle height = g.createImage("height", colorDesc());
    ImageHandle target = g.createImage("target", colorDesc());
    ImageHandle h1 = pass(g, "make height", PassKind::Compute, [&](PassBuilder& b, Out& o) {
                         o.image = b.storageWrite(height);
                     }).image;
    ImageHandle out = pass(g, "displace", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                          b.sample(h1, VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT);
                          b.sample(h1, VK_SHADER_STAGE_GEOMETRY_BIT);
                          o.image = b.colorAttachment(target);
                      }).image;
    ImageHandle out2 = pass(g, "refine", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                           b.sample(h1, VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT);
                           o.image = b.colorAttachment(out, AttachmentLoad::load());
                       }).image;
    g.exportImage(out2, Access::TransferSrc);
    g.compile();
    ASSERT_EQ(g.passes().size(), 3u);
    expectBarriers(g.barriersBefore(1),
                   {{"height", 0, 1, COMPUTE, S_WRITE, GENERAL, TES | GEOM, SAMPLED, READ_ONLY},
                    {"target", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L}},
                   "displace");
    // A reader in a stage the write was not yet made visible to gets its own barrier. The
    // layout transition made the compute write available, so it chains on the transition's
    // stages with no source access (see SyncState::apply).
    expectBarriers(g.barriersBefore(2),
                   {{"height", 0, 1, TES | GEOM, NONE_A, READ_ONLY, TCS, SAMPLED, READ_ONLY},
                    {"target", 0, 1, COLOR_OUT, COLOR_W, COLOR_L, COLOR_OUT, COLOR_RW, COLOR_L}},
                   "refine");
}

TEST(GraphStages, StorageReadsFromGraphicsShaders) {
    RenderGraph g;
    ImageHandle table = g.createImage("table", colorDesc());
    BufferHandle points = g.createBuffer("points", {256});
    ImageHandle target = g.createImage("target", colorDesc());
    const Out& fill = pass(g, "fill", PassKind::Compute, [&](PassBuilder& b, Out& o) {
        o.image = b.storageWrite(table);
        o.buffer = b.write(points, Access::StorageBufferWriteCompute);
    });
    ImageHandle out = pass(g, "draw", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                          b.storageRead(fill.image, VK_SHADER_STAGE_GEOMETRY_BIT);
                          b.read(fill.buffer, Access::StorageBufferReadGraphics);
                          o.image = b.colorAttachment(target);
                      }).image;
    g.exportImage(out, Access::TransferSrc);
    g.compile();
    EXPECT_EQ(g.passes()[1].uses[0].access, Access::StorageReadGraphics);
    expectBarriers(g.barriersBefore(1),
                   {{"table", 0, 1, COMPUTE, S_WRITE, GENERAL, GRAPHICS_SHADERS, S_READ, GENERAL},
                    {"target", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L},
                    {"points", 0, 1, COMPUTE, S_WRITE, UNDEF, GRAPHICS_SHADERS, S_READ, UNDEF}},
                   "draw");
}

TEST(GraphStages, SampleAndStorageReadRejectStageMasks) {
    RenderGraph g;
    ImageHandle img = g.createImage("img", colorDesc());
    expectError(
        [&] {
            pass(g, "bad sample", PassKind::Graphics, [&](PassBuilder& b, Out&) {
                b.sample(img, VkShaderStageFlagBits(VK_SHADER_STAGE_ALL_GRAPHICS));
            });
        },
        {"bad sample", "one shader stage"});
    expectError(
        [&] {
            pass(g, "bad storage", PassKind::Graphics, [&](PassBuilder& b, Out&) {
                b.storageRead(img, VkShaderStageFlagBits(VK_SHADER_STAGE_VERTEX_BIT |
                                                         VK_SHADER_STAGE_FRAGMENT_BIT));
            });
        },
        {"bad storage", "one shader stage"});
}

// Two shadow passes each render one layer of a 2-layer depth array; a lighting pass samples
// the whole array. Each shadow pass transitions only its own layer, neither culls the other,
// and the lighting pass gets one barrier covering both layers.
TEST(GraphLayerBarriers, ShadowLayersGetPerLayerBarriersThenOneForTheArray) {
    RenderGraph g;
    ImageHandle shadow = g.createImage("shadow", depthArray(2));
    ImageHandle target = g.createImage("target", colorDesc());
    ImageHandle s1 = pass(g, "shadow 0", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                         o.image = b.depthAttachment(shadow, 1.0f, 0);
                     }).image;
    ImageHandle s2 = pass(g, "shadow 1", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                         o.image = b.depthAttachment(s1, 1.0f, 1);
                     }).image;
    ImageHandle out = pass(g, "lit", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                          b.sample(s2);
                          o.image = b.colorAttachment(target);
                      }).image;
    g.exportImage(out, Access::TransferSrc);
    g.compile();
    ASSERT_EQ(g.passes().size(), 3u) << g.dump();
    const Subresource layer1 = g.passes()[1].uses[0].range;
    EXPECT_EQ(layer1, (Subresource{0, 1, 1, 1}));
    expectBarriers(
        g.barriersBefore(0),
        {{"shadow", 0, 1, NONE_S, NONE_A, UNDEF, TESTS, DEPTH_R | DEPTH_W, DEPTH_L, 0, 1}},
        "shadow 0");
    expectBarriers(
        g.barriersBefore(1),
        {{"shadow", 0, 1, NONE_S, NONE_A, UNDEF, TESTS, DEPTH_R | DEPTH_W, DEPTH_L, 1, 1}},
        "shadow 1");
    expectBarriers(g.barriersBefore(2),
                   {{"shadow", 0, 1, TESTS, DEPTH_W, DEPTH_L, FRAG, SAMPLED, READ_ONLY, 0, 2},
                    {"target", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L}},
                   "lit");
}

// One face of a cube's mip 1 is rendered: the barrier names that face and level only.
TEST(GraphLayerBarriers, CubeFaceAttachmentDeclaresOneFace) {
    RenderGraph g;
    ImageDesc d = colorDesc(32, 2);
    d.kind = ImageKind::Cube;
    ImageHandle cube = g.createImage("cube", d);
    ImageHandle face =
        pass(g, "face 3", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
            o.image = b.colorAttachment(cube, AttachmentLoad::clearColor(1, 0, 0, 1), 1, 3);
        }).image;
    g.exportImage(face, Access::SampledFragment);
    g.compile();
    expectBarriers(g.barriersBefore(0),
                   {{"cube", 1, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L, 3, 1}},
                   "face 3");
    EXPECT_NE(g.imageUsage(cube) & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0u);
}

TEST(GraphLayerBarriers, LayerOutOfRangeNamesPassAndImage) {
    RenderGraph g;
    ImageHandle shadow = g.createImage("shadow", depthArray(2));
    ImageHandle s = pass(g, "shadow 2", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                        o.image = b.depthAttachment(shadow, 1.0f, 2);
                    }).image;
    g.exportImage(s, Access::SampledFragment);
    expectError([&] { g.compile(); }, {"shadow 2", "'shadow'", "layers [2, 3)", "2 layers"});
}

TEST(GraphLayerBarriers, AttachmentOverSomeLayersIsAnError) {
    RenderGraph g;
    ImageHandle shadow = g.createImage("shadow", depthArray(4));
    ImageHandle s = pass(g, "two cascades", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                        o.image = b.write(shadow, Access::DepthAttachment, {0, 1, 1, 2});
                    }).image;
    g.exportImage(s, Access::SampledFragment);
    expectError([&] { g.compile(); }, {"two cascades", "'shadow'", "one mip of one layer"});
}

// A depth pre-pass, then a pass that only tests against it: the depth image moves to
// DEPTH_STENCIL_READ_ONLY, waiting for the pre-pass's depth writes; the read-only pass keeps
// it loaded (the graph begins rendering with LOAD and STORE_OP_NONE).
TEST(GraphLayerBarriers, DepthReadAfterDepthWrite) {
    RenderGraph g;
    ImageDesc dd = colorDesc(32, 1);
    dd.format = VK_FORMAT_D32_SFLOAT;
    ImageHandle depth = g.createImage("depth", dd);
    ImageHandle target = g.createImage("target", colorDesc(32, 1));
    ImageHandle d1 = pass(g, "pre-pass", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                         o.image = b.depthAttachment(depth, 1.0f);
                     }).image;
    ImageHandle out = pass(g, "depth tested", PassKind::Graphics, [&](PassBuilder& b, Out& o) {
                          b.depthRead(d1);
                          o.image = b.colorAttachment(target);
                      }).image;
    g.exportImage(out, Access::TransferSrc);
    g.compile();
    ASSERT_EQ(g.passes().size(), 2u) << "the depth pre-pass must survive culling";
    const ResourceUse& read = g.passes()[1].uses[0];
    EXPECT_FALSE(read.write);
    ASSERT_TRUE(read.attachment.has_value());
    EXPECT_EQ(read.attachment->op, AttachmentLoad::Op::Load);
    expectBarriers(g.barriersBefore(1),
                   {{"depth", 0, 1, TESTS, DEPTH_W, DEPTH_L, TESTS, DEPTH_R, DEPTH_RO},
                    {"target", 0, 1, NONE_S, NONE_A, UNDEF, COLOR_OUT, COLOR_RW, COLOR_L}},
                   "depth tested");
}
