#pragma once
// What the images derived from a material's height field share (the normal technique's derived
// normal map, relief's max-mip quadtree): a compute pass that writes level 0 of the image from
// the height field — the uploaded height image (binding 0, sampled) or a built-in function
// (its TEXEL_HEIGHT_* as specialization constant 0) — into binding 1, one invocation per texel
// in 8x8 groups, then the rest of the chain by passes/mipgen with the image's own filter. Run
// once per asset in GpuScene's upload; the graph derives the barriers.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "passes/mipgen/mip_generator.h"

#include <map>
#include <span>
#include <string>

namespace texel {

struct HeightImageShaders {
    std::string name;                       // "normal map", "height max": pass, pipeline names
    std::span<const uint32_t> fromImage;    // SPIR-V reading binding 0
    std::span<const uint32_t> fromFunction; // SPIR-V evaluating the built-in function
    uint32_t pushConstantBytes = 0;         // the shaders' push constants
    MipFilter chain = MipFilter::Box;       // how the levels above 0 are made
};

// A DerivedImage with `desc`'s format and size and every level (the usages the compute pass and
// the mip chain need); InputError when the device cannot make its chain (named by `key`).
DerivedImage heightDerivedImage(std::string param, std::string key, std::string name,
                                VkFormat format, uint32_t width, uint32_t height,
                                const MipGenerator& mips);

// The DerivedImageRecorder GpuScene takes from an object with GpuScene's plan() and record();
// `source` must outlive the upload.
template <class Source> DerivedImageRecorder derivedImageRecorder(Source& source) {
    DerivedImageRecorder r;
    // Images derived from the material and its height alone ignore the mesh.
    r.plan = [&source](const Material& m, const Image* height, const DerivedMesh&) {
        return source.plan(m, height);
    };
    r.record = [&source](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                         const ImageDesc& desc, const DerivedMesh&) {
        return source.record(g, m, height, target, desc);
    };
    return r;
}

class HeightImagePass {
  public:
    // texelFetch ignores the sampler's filter: any sampler fills the height's descriptor.
    HeightImagePass(Context& ctx, SamplerCache& samplers, MipGenerator& mips,
                    HeightImageShaders shaders)
        : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), mips_(mips),
          shaders_(std::move(shaders)) {}
    // Level 0 of `target` (`desc`) from `material`'s height field (`height`: its image, invalid
    // for a built-in function) with the shaders' push constants, then the chain; returns the
    // final handle.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc,
                       std::span<const std::byte> constants);

  private:
    const Pipeline& pipeline(int heightKind);
    Context& ctx_;
    VkSampler sampler_;
    MipGenerator& mips_;
    HeightImageShaders shaders_;
    std::map<int, Pipeline> pipelines_; // by TEXEL_HEIGHT_*
};

} // namespace texel
