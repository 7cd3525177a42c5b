// Rendering into single layers of a depth array, a depth-test-only pass, and sampling the whole
// array through a sampler2DArrayShadow, all with barriers derived by the render graph, on
// lavapipe with validation and synchronization validation on.
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"
#include "engine/render/upload.h"
#include "engine/vk/check.h"
#include "shaders/graphtest/ramp.vert.h"
#include "shaders/graphtest/shadow_layers.frag.h"
#include "shaders/graphtest/white.frag.h"
#include "tests/harness/gpu_test.h"

namespace texel::test {
namespace {

constexpr uint32_t kW = 16, kH = 4;
// Depth cleared into each layer; the ramp's depth at column x is (x + 0.5) / kW.
constexpr float kLayerDepth[2] = {0.25f, 0.75f};

class GraphLayers : public GpuTest {};

struct Pass {
    ImageHandle depth, color;
};

// Pixels of column x pass "ramp depth <= layer depth" (the pipeline's LESS_OR_EQUAL).
bool passes(uint32_t x, float layerDepth) {
    return (float(x) + 0.5f) / float(kW) <= layerDepth;
}

TEST_F(GraphLayers, PerLayerDepthThenDepthTestOnlyThenShadowArraySampling) {
    Context& c = ctx();
    Pipeline depthTested = createGraphicsPipeline(
        c, {.name = "graphtest depth tested",
            .shaders = {{spirvOf(spv_graphtest_ramp_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_graphtest_white_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
            .cullMode = VK_CULL_MODE_NONE,
            .colorFormats = {VK_FORMAT_R8G8B8A8_UNORM},
            .depthFormat = VK_FORMAT_D32_SFLOAT,
            .depthTest = true,
            .depthWrite = false});
    Pipeline shadowLookup = createGraphicsPipeline(
        c,
        {.name = "graphtest shadow layers",
         .shaders = {{spirvOf(spv_graphtest_ramp_vert), VK_SHADER_STAGE_VERTEX_BIT},
                     {spirvOf(spv_graphtest_shadow_layers_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
         .bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
         .cullMode = VK_CULL_MODE_NONE,
         .colorFormats = {VK_FORMAT_R8G8B8A8_UNORM},
         .depthTest = false,
         .depthWrite = false});
    // A comparison sampler made by hand (written before SamplerCache had compareEnable);
    // nearest, so each lookup is one 0/1 result.
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.compareEnable = VK_TRUE;
    si.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL; // 1 where ref <= stored depth
    VkSampler sampler;
    TEXEL_VK(vkCreateSampler(c.device(), &si, nullptr, &sampler));

    RenderGraph g;
    ImageDesc shadowDesc{.kind = ImageKind::Array2D,
                         .format = VK_FORMAT_D32_SFLOAT,
                         .width = kW,
                         .height = kH,
                         .layers = 2};
    ImageDesc colorDesc{.format = VK_FORMAT_R8G8B8A8_UNORM, .width = kW, .height = kH};
    ImageHandle shadow = g.createImage("shadow array", shadowDesc);
    const ImageHandle testedColor = g.createImage("tested", colorDesc);
    const ImageHandle lookupColor = g.createImage("lookup", colorDesc);
    for (uint32_t layer = 0; layer < 2; ++layer)
        shadow = g.addPass<Pass>(
                      "shadow layer " + std::to_string(layer), PassKind::Graphics,
                      [&](PassBuilder& b, Pass& d) {
                          d.depth = b.depthAttachment(shadow, kLayerDepth[layer], layer);
                      },
                      [](const PassResources&, const Pass&, VkCommandBuffer) {})
                     .depth;
    const Pass& tested = g.addPass<Pass>(
        "depth tested", PassKind::Graphics,
        [&](PassBuilder& b, Pass& d) {
            d.color = b.colorAttachment(testedColor, AttachmentLoad::clearColor(0, 0, 0, 0));
            d.depth = b.depthRead(shadow, 1);
        },
        [&](const PassResources&, const Pass&, VkCommandBuffer cmd) {
            depthTested.bind(cmd);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    const Pass& lookup = g.addPass<Pass>(
        "shadow lookup", PassKind::Graphics,
        [&](PassBuilder& b, Pass& d) {
            d.depth = b.sample(tested.depth);
            d.color = b.colorAttachment(lookupColor);
        },
        [&](const PassResources& r, const Pass& d, VkCommandBuffer cmd) {
            const VkDescriptorImageInfo info{sampler, r.view(d.depth),
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            const VkWriteDescriptorSet write = imageWrite(0, &info);
            shadowLookup.bind(cmd);
            shadowLookup.push(cmd, {&write, 1});
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    Readback testedBack(allocator(), g, tested.color, colorDesc, "tested");
    Readback lookupBack(allocator(), g, lookup.color, colorDesc, "lookup");
    Readback layer0(allocator(), g, lookup.depth, shadowDesc, "shadow layer 0", 0, 0);
    Readback layer1(allocator(), g, lookup.depth, shadowDesc, "shadow layer 1", 0, 1);
    g.run(c, allocator());
    vkDestroySampler(c.device(), sampler, nullptr);

    // Each layer holds its own pass's value, and the read-only pass left layer 1 intact.
    for (uint32_t layer = 0; layer < 2; ++layer) {
        const ImageData depth = layer == 0 ? layer0.result() : layer1.result();
        ASSERT_EQ(depth.type, PixelType::F32);
        size_t wrong = 0;
        for (uint32_t i = 0; i < kW * kH; ++i)
            wrong += depth.data<float>()[i] != kLayerDepth[layer];
        EXPECT_EQ(wrong, 0u) << "layer " << layer << " first texel " << depth.data<float>()[0];
    }
    const ImageData t = testedBack.result(), l = lookupBack.result();
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
            const uint8_t* tp = t.data<uint8_t>() + 4 * (y * kW + x);
            const uint8_t* lp = l.data<uint8_t>() + 4 * (y * kW + x);
            EXPECT_EQ(tp[0], passes(x, kLayerDepth[1]) ? 255 : 0) << "depth-test-only pass";
            EXPECT_EQ(lp[0], passes(x, kLayerDepth[0]) ? 255 : 0) << "layer 0 through the array";
            EXPECT_EQ(lp[1], passes(x, kLayerDepth[1]) ? 255 : 0) << "layer 1 through the array";
        }
}

} // namespace
} // namespace texel::test
