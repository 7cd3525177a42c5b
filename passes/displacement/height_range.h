#pragma once
// Displacement's min-max chain (tess_error_pixels on a height image): an RGBA32F image, built
// once per height image in GpuScene's upload (a DerivedImageRecorder FrameRenderer supplies),
// whose level-L texel holds (-min, max) of h over its node: level 0 by a compute pass
// (shaders/displacement/height_range.comp.glsl, one texel per cell between the height image's
// texel centres, as relief's quadtree, passes/parallax/height_max.h), the levels above by
// passes/mipgen's per-channel max chain. The control shader reads it as "height_range"
// (binding 8) to bound each patch edge's and each patch's relief from the height's own max and
// min over it, instead of from 3 samples that a detailed height map slips between.
#include "passes/height/height_image_pass.h"

namespace texel {

// Whether a material's tessellation levels come from the min-max chain: displacement on the
// tessellation path with tess_error_pixels > 0 and a height image (a file, or a procedural
// height baked at upload: texture spectral's field).
bool wantsHeightRange(const Material& material);

class HeightRangeChain {
  public:
    HeightRangeChain(Context& ctx, SamplerCache& samplers, MipGenerator& mips);
    // The image such a material needs, bound as "height_range" (nullopt for other materials).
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

// A recorder that owns its chain (FrameRenderer's list holds it); `samplers` and `mips` must
// outlive it.
DerivedImageRecorder heightRangeRecorder(Context& ctx, SamplerCache& samplers, MipGenerator& mips);

} // namespace texel
