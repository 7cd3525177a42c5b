#pragma once
// MipGenerator: fills every mip level of an image from level 0 with compute passes in the
// render graph (one pass per level, per-mip subresource handles, no hand-written barriers).
// 2D, cube (each face) and 2D-array images; RGBA8 sRGB (decoded, filtered in linear light,
// re-encoded through a UNORM storage view), RGBA8 UNORM, RGBA16F, RGBA32F; any size (odd
// dimensions use the 3-tap polyphase box, 1xN and Nx1 go down to 1x1).
//
//   MipGenerator mips(ctx);
//   ImageHandle h = graph.importImage("albedo", external(image));   // level 0 filled
//   h = mips.record(graph, h, image.desc(), MipFilter::Box);
//
// The image needs SAMPLED and STORAGE usage (an sRGB one also mutableFormat = true) and its level 0
// written by an earlier pass (or an imported state). See docs/antialiasing.md.
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"

#include <map>

namespace texel {

enum class MipFilter {
    Box,     // the lecture's square (2x2, 3-tap for odd sizes) filter
    Lanczos, // Lanczos-windowed sinc, a = 2: sharper, less aliasing than the box
    Min,     // min over the box footprint (height maps: conservative lower bound)
    Max,     // max over the box footprint (height maps: relief / POM acceleration)
};
const char* mipFilterName(MipFilter filter);
MipFilter parseMipFilter(const std::string& name); // "box" | "lanczos" | "min" | "max"

class MipGenerator {
  public:
    explicit MipGenerator(Context& ctx);
    ~MipGenerator();
    MipGenerator(const MipGenerator&) = delete;
    MipGenerator& operator=(const MipGenerator&) = delete;

    // Adds one compute pass per level 1..mipLevels-1 of `image` (all layers), each reading the
    // level above; returns the handle after the last. desc.mipLevels = 0 means the full chain.
    ImageHandle record(RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
                       MipFilter filter = MipFilter::Box, const std::string& name = "image");

    // Throws InputError naming `name` unless record() can handle `desc` on this device.
    void requireSupported(const ImageDesc& desc, const std::string& name) const;

  private:
    const Pipeline& boxPipeline(VkFormat format, bool even);

    Context& ctx_;
    std::map<int, Pipeline> box_; // box/min/max shaders by format and path, made on first use
    Pipeline lanczos_;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

} // namespace texel
