// Scene textures' mip chains: FrameRenderer gives GpuScene the compute box chain
// (passes/mipgen), so an odd-sized texture's levels are the exact box average of the level
// above (3-tap weights, sRGB averaged in linear light) — not vkCmdBlitImage's bilinear taps,
// which skip part of the source on odd sizes (MipgenBlit reports up to 97 LSB).
#include "engine/io/save_image.h"
#include "engine/reference/mip_chain.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/quad_scene.h"
#include "tests/harness/gpu_test.h"

#include <cstdlib>
#include <memory>
#include <random>

namespace texel::test {
namespace {

class SceneTextureMips : public GpuTest {};

TEST_F(SceneTextureMips, OddSizedTextureGetsTheBoxChain) {
    const std::filesystem::path texPath = testOutputDir() / "scene_mips_texture.png";
    ImageData texture = ImageData::make(37, 23, 4, PixelType::U8, ColorSpace::SRGB);
    std::mt19937 rng(3);
    for (std::byte& b : texture.bytes)
        b = std::byte(rng());
    saveImage(texPath, texture);
    const Scene scene = loadSceneText(facingQuadScene(texPath.string(), "filter = \"trilinear\""),
                                      "scene_mips", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const Image& image = *renderer.gpuScene().draws().at(0).texture;
    ASSERT_EQ(image.desc().mipLevels, 6u);

    RenderGraph graph;
    ImageHandle h = graph.importImage(image.name(), external(image),
                                      ImageState::after(Access::SampledFragment));
    std::vector<std::unique_ptr<Readback>> reads;
    for (uint32_t m = 0; m < image.desc().mipLevels; ++m)
        reads.push_back(std::make_unique<Readback>(allocator(), graph, h, image.desc(),
                                                   "scene mip " + std::to_string(m), m));
    graph.run(ctx(), allocator());

    const std::vector<ImageData> ref = buildStoredMipChain(texture, MipReduce::Box);
    int worst = 0;
    for (uint32_t m = 1; m < image.desc().mipLevels; ++m) {
        const ImageData gpu = reads[m]->result();
        ASSERT_EQ(gpu.width, ref[m].width);
        ASSERT_EQ(gpu.height, ref[m].height);
        for (size_t i = 0; i < gpu.byteSize(); ++i)
            worst = std::max(
                worst, std::abs(int(gpu.data<uint8_t>()[i]) - int(ref[m].data<uint8_t>()[i])));
    }
    EXPECT_LE(worst, 1);
    std::printf("[ measured ] scene texture 37x23 sRGB, levels 1-5 vs the CPU box chain: max %d "
                "LSB\n",
                worst);
}

} // namespace
} // namespace texel::test
