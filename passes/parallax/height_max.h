#pragma once
// Relief's max-mip quadtree (relief_accel = "quadtree"; Drobot 2009, quadtree displacement
// mapping): an R32F image whose texel at level L bounds h from above over its node of the
// field, built once per asset in GpuScene's upload (a DerivedImageRecorder, supplied by
// FrameRenderer): level 0 by a compute pass (shaders/parallax/height_max.comp.glsl), then
// passes/mipgen's max chain (MipFilter::Max) above it. The relief shader skips every node the
// ray passes above (shaders/parallax/relief_quadtree.inc).
// Level 0's cells: for a height image, the cells between its texel centres (the image's size,
// offset half a texel), over which the level-0 bilinear surface is bounded exactly by the four
// corner texels; for a built-in function, kFunctionMaxSize^2 cells of the tile, bounded by
// dense samples plus the function's slope bound.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "passes/mipgen/mip_generator.h"

#include <map>

namespace texel {

constexpr uint32_t kFunctionMaxSize = 256;

// Whether a material traces its relief through the quadtree (relief, relief_accel = quadtree).
bool wantsHeightMax(const Material& material);

class HeightMaxChain {
  public:
    // texelFetch ignores the sampler's filter: any sampler fills the height's descriptor.
    HeightMaxChain(Context& ctx, SamplerCache& samplers, MipGenerator& mips)
        : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), mips_(mips) {}
    // The image a quadtree material needs, bound as "height_max" (nullopt for other materials).
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    // Level 0 of `target` from the height field, then the max chain; returns the final handle.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    // The DerivedImageRecorder GpuScene takes; `this` must outlive the upload.
    DerivedImageRecorder recorder();

  private:
    const Pipeline& pipeline(int heightKind);
    Context& ctx_;
    VkSampler sampler_;
    MipGenerator& mips_;
    std::map<int, Pipeline> pipelines_; // by TEXEL_HEIGHT_*
};

} // namespace texel
