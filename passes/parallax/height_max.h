#pragma once
// Relief's max-mip quadtree (relief_accel = "quadtree"; Drobot 2009, quadtree displacement
// mapping): an RGBA32F image built once per asset in GpuScene's upload (a DerivedImageRecorder,
// supplied by FrameRenderer). Level 0, by a compute pass (shaders/parallax/height_max.comp.glsl),
// holds each cell's four corner heights: the cells between a height image's texel centres (its
// size, offset half a texel), over which its level-0 bilinear surface is exactly the corners'
// interpolation; or kFunctionMaxSize^2 cells of a built-in function's tile, whose bilinear
// interpolation is then the surface traced. passes/mipgen's max chain (MipFilter::Max, per
// channel) goes above it, so max(r, g, b, a) of a level-L texel bounds h over its node. The
// relief shader skips every node the ray passes above and meets the level-0 patches exactly
// (shaders/parallax/relief_quadtree.inc).
// Why the quadtree rather than relaxed cone-step maps (Policarpo & Oliveira 2007): its
// precompute is one pass over the texels plus mipgen's max chain (a cone map searches a window
// around every texel, O(N^2 w^2), slow on lavapipe for a 1024^2 map and a wide window), and its
// bound is exact, so the search is conservative with no tuning (a relaxed cone may overshoot
// and needs a binary search after it).
#include "passes/height/height_image_pass.h"

namespace texel {

constexpr uint32_t kFunctionMaxSize = 256;

// Whether a material reads the chain: relief's quadtree (relief_accel = quadtree) or pom's
// max-mip start (pom_accel = max).
bool wantsHeightMax(const Material& material);

// Whether the parallax family reads its height image as depth, h = 1 - value (parallax_map =
// "depth", Policarpo's relief maps): the convention of a height image file only. A height texel
// bakes (height "solid", texture spectral's field too) is stored as height even when the
// scene's parallax_map says depth: a --set that switches height away from the file lets the
// file's parallax_map through unread (TechniqueParams::check), and it must stay unread. The
// shader's DEPTH_MAP and the max chain's both come from here.
bool heightStoresDepth(const Material& material);

class HeightMaxChain {
  public:
    HeightMaxChain(Context& ctx, SamplerCache& samplers, MipGenerator& mips);
    // The image a quadtree material needs, bound as "height_max" (nullopt for other materials).
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    // Level 0 of `target` from the height field, then the max chain; returns the final handle.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    // The DerivedImageRecorder GpuScene takes; `this` must outlive the upload.
    DerivedImageRecorder recorder();

  private:
    MipGenerator& mips_;
    HeightImagePass pass_;
};

} // namespace texel
