#pragma once
// MipGenerator: fills every mip level of an image from level 0 with compute passes in the
// render graph (per-mip subresource handles, no hand-written barriers).
// 2D, cube (each face) and 2D-array images; RGBA8 sRGB (decoded, filtered in linear light,
// re-encoded through a UNORM storage view), RGBA8 UNORM, RGBA16F, RGBA32F; any size (odd
// dimensions use the 3-tap polyphase box, 1xN and Nx1 go down to 1x1).
//
//   MipGenerator mips(ctx);
//   ImageHandle h = graph.importImage("albedo", external(image));   // level 0 filled
//   h = mips.record(graph, h, image.desc(), MipFilter::Box);
//
// The image needs STORAGE usage (an sRGB one also mutableFormat = true; prepareImage) and its level
// 0 written by an earlier pass (or an imported state); the passes bind the Image's storage views
// (PassResources::storageView), an import's included. See docs/antialiasing.md.
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"

#include <map>
#include <span>
#include <string>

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
    MipGenerator(const MipGenerator&) = delete;
    MipGenerator& operator=(const MipGenerator&) = delete;

    // Adds compute passes filling levels 1..mipLevels-1 of `image` (all layers) from the level
    // above; returns the handle after the last. desc.mipLevels = 0 means the full chain. Box
    // chains take three levels per pass where the sizes allow (sides multiples of 8), one per
    // pass otherwise; both give the chain of stored levels (the same within 1 LSB / 4 half ULPs:
    // lavapipe's format conversions against the shader's rounding).
    ImageHandle record(RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
                       MipFilter filter = MipFilter::Box, const std::string& name = "image");

    // One level per pass always (the fallback path; for tests and benchmarks).
    void setPerLevelOnly(bool perLevelOnly) { perLevelOnly_ = perLevelOnly; }

    // Whether record() takes an image of this format, kind and size, once made with
    // prepareImage() (which adds the usage and flags record() needs: STORAGE, and for sRGB
    // mutableFormat).
    bool takes(const ImageDesc& desc) const;
    static void prepareImage(ImageDesc& desc);

    // Throws InputError naming `name` unless record() can handle `desc` on this device.
    void requireSupported(const ImageDesc& desc, const std::string& name) const;

  private:
    const Pipeline& pipeline(const std::string& name, std::span<const uint32_t> code,
                             uint32_t storageImages, uint32_t pushConstantBytes);
    const Pipeline& boxPipeline(VkFormat format, bool even);
    const Pipeline& levels3Pipeline(VkFormat format);
    const Pipeline& lanczosRowsPipeline(VkFormat format);
    const Pipeline& lanczosColumnsPipeline();
    ImageHandle recordLanczosLevel(RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
                                   uint32_t level, const std::string& name);

    bool takesThreeLevels(const ImageDesc& desc, MipFilter filter, uint32_t level);
    ImageHandle recordLevel(RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
                            MipFilter filter, uint32_t level, const std::string& name);
    ImageHandle recordThreeLevels(RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
                                  uint32_t level, const std::string& name);

    Context& ctx_;
    std::map<std::string, Pipeline> pipelines_; // by name, made on first use
    bool perLevelOnly_ = false;
};

} // namespace texel
