#pragma once
// The forward pass: draws every mesh of a GpuScene with its base texture and Blinn-Phong
// lighting into an HDR color target with depth. The texture is an image or a function texture
// (function_textures.glsl); its coordinate comes from the material's mapping, computed per
// fragment (uv, planar, cylindrical, spherical, cube, triplanar: mapping.glsl, docs/mapping.md).
// It is the pass later techniques extend or replace.
//
// Filters (material.filter, docs/filtering.md): nearest/bilinear/trilinear/anisotropic are
// samplers; `sat` averages the footprint's bounding box with a summed-area table (Crow 1984)
// that GpuScene's upload precomputes (passes/sat/texture_sat.h); `reference` integrates the
// texture over the pixel's exact quadrilateral in the fragment shader (slow).
//
// One fragment shader (shaders/forward/mesh.frag.glsl) whose per-draw choices -- mapping,
// inverse, seam, function texture, filter -- are specialization constants: a pipeline per
// combination the scene's draws use, all created by prepare().
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/technique.h"

#include <compare>
#include <map>
#include <memory>

namespace texel {

class ForwardPass : public Technique {
  public:
    ForwardPass(Context& ctx, SamplerCache& samplers);

    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    // One graphics pass drawing `draws` into frame.hdr/depth, reading the shadow maps.
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

    // The fragment shader's specialization constants for one draw, reduced to the choices its
    // code depends on (e.g. the seam for UV mapping, the sampler filter for an image), so draws
    // that run the same code share a pipeline. Public for tests.
    struct Variant {
        int mapping = 0, inverse = 0, seam = 0, function = 0, filter = 0; // TEXEL_* values
        FrameVariant frame;
        auto operator<=>(const Variant&) const = default;
    };
    static Variant variantOf(const Material& material, const FrameVariant& frame);
    size_t pipelineCount() const { return pipelines_.size(); }

  private:
    VkSampler samplerFor(const Material& material) const;
    Pipeline createPipeline(const Variant& variant) const;
    Context& ctx_;
    mutable PipelineVariants<Variant> pipelines_;
    SamplerCache& samplers_;
    float maxAnisotropy_;
};

} // namespace texel
