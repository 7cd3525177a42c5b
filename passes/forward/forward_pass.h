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
#include "engine/render/pipeline.h"
#include "passes/technique.h"

#include <array>
#include <memory>

namespace texel {

class ForwardPass : public Technique {
  public:
    ForwardPass(Context& ctx, SamplerCache& samplers);

    void prepare(const GpuScene& scene, std::span<const uint32_t> draws) const override;
    // One graphics pass drawing `draws` into frame.hdr/depth, reading the shadow maps.
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    VkSampler samplerFor(const Material& material) const;
    // One pipeline per fragment-shader variant (shaders/common/forward_mesh_frag.glsl).
    struct FilterVariant {
        enum { Samplers = 0, Sat = 1, Reference = 2 };
    };
    static int variantOf(const Material& material);
    const Pipeline& pipelineFor(int variant) const; // created on first use
    Context& ctx_;
    mutable std::array<std::unique_ptr<Pipeline>, 3> pipelines_;
    SamplerCache& samplers_;
    float maxAnisotropy_;
};

} // namespace texel
