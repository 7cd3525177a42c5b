// The forward technique's pipelines specialize its fragment shader per draw (mapping, inverse,
// seam, function texture, filter as specialization constants); its UBER constant reads the same
// choices from the per-draw uniform at run time instead (the benchmark's comparison). Both must
// draw the same picture, byte for byte, over every mapping, inverse, seam and filter; and the
// default scene gets one pipeline per distinct choice, none on a frame's path.
#include "engine/scene/scene_loader.h"
#include "passes/forward/forward_pass.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>

namespace texel::test {
namespace {

class ForwardVariants : public GpuTest {};

ImageData render(Context& ctx, Allocator& allocator, const Scene& scene, bool uber) {
    FrameRendererOptions options;
    options.uberShaders = uber;
    FrameRenderer renderer(ctx, allocator, scene, kDisplayFormat, options);
    return renderer.render().display;
}

void expectSameAsUber(Context& ctx, Allocator& allocator, const std::string& name,
                      std::vector<std::string> sets) {
    sets.push_back("output.width=96");
    sets.push_back("output.height=64");
    const Scene scene = loadScene(name, sets);
    const ImageData variants = render(ctx, allocator, scene, false);
    const ImageData uber = render(ctx, allocator, scene, true);
    size_t differ = 0;
    for (size_t i = 0; i < variants.bytes.size(); ++i)
        differ += variants.bytes[i] != uber.bytes[i];
    std::string what = name;
    for (const std::string& s : sets)
        what += " " + s;
    EXPECT_EQ(differ, 0u) << what;
}

TEST_F(ForwardVariants, SameAsUberShaderForEveryMapping) {
    for (const char* mapping : {"uv", "planar", "cylindrical", "spherical", "cube", "triplanar"})
        expectSameAsUber(ctx(), allocator(), "mapping-teapot",
                         {std::string("material.mapping=") + mapping});
    for (const char* mapping : {"spherical", "cube"})
        expectSameAsUber(ctx(), allocator(), "mapping-teapot",
                         {std::string("material.mapping=") + mapping, "material.seam=naive"});
    for (const char* scene : {"mapping-cylinder", "mapping-sphere", "default", "compose"})
        expectSameAsUber(ctx(), allocator(), scene, {});
    expectSameAsUber(ctx(), allocator(), "compose", {"light.0.shadow=false"});
}

TEST_F(ForwardVariants, SameAsUberShaderForEveryFilter) {
    // filter-plane: a function texture (checker) and an image (uv-grid).
    for (const char* filter :
         {"nearest", "bilinear", "trilinear", "anisotropic", "sat", "reference"})
        expectSameAsUber(ctx(), allocator(), "filter-plane",
                         {std::string("material.filter=") + filter});
}

TEST_F(ForwardVariants, OnePipelinePerDistinctChoice) {
    // default: four meshes, all uv-mapped and trilinear; the cube and the torus share `stripes`.
    Scene scene = loadScene("default", {"output.width=32", "output.height=18"});
    checkTechniques(scene); // the parameters' defaults, as FrameRenderer's upload has them
    SamplerCache samplers(ctx());
    GpuScene gpuScene(ctx(), allocator(), scene);
    ForwardPass pass(ctx(), samplers);
    std::vector<uint32_t> draws(gpuScene.draws().size());
    for (uint32_t i = 0; i < draws.size(); ++i)
        draws[i] = i;
    pass.prepare(gpuScene, draws, FrameVariant{});
    EXPECT_EQ(pass.pipelineCount(), 3u);
    pass.prepare(gpuScene, draws, FrameVariant{.shadows = false});
    EXPECT_EQ(pass.pipelineCount(), 6u);
    pass.prepare(gpuScene, draws, FrameVariant{.shadows = true, .uber = true});
    // One per filter family and whole shininess (the sphere's 64, the others' 32: lighting.glsl's
    // TEXEL_SHININESS is a variant in uber mode too).
    EXPECT_EQ(pass.pipelineCount(), 8u);
}

} // namespace
} // namespace texel::test
