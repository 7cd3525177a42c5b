#pragma once
// The forward pass: draws every mesh of a GpuScene with its base texture and Blinn-Phong
// lighting into an HDR color target with depth. The base colour is the material module's
// (shaders/common/surface_material.glsl, passes/material/surface_material.h): an image or a
// function texture, through the material's mapping (uv, planar, cylindrical, spherical, cube,
// triplanar: docs/mapping.md) and filter (nearest/bilinear/trilinear/anisotropic samplers; `sat`,
// a summed-area table (Crow 1984) the upload precomputes; `reference`, the texture integrated
// over the pixel's exact quadrilateral: docs/filtering.md). It is the pass later techniques
// extend or replace.
//
// One fragment shader (shaders/forward/mesh.frag.glsl) whose per-draw choices are the module's
// specialization constants and forward's own (forward_material.h: alpha mode and cutoff,
// occlusion and emissive maps; the cull mode and blend state are pipeline state): a pipeline
// per Variant the scene's draws use, all created, and every draw's choices resolved, by
// prepare(). Draws with alpha_mode = blend are recorded in the frame's blended stage
// (drawsBlended), the others in the opaque one.
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/forward/forward_material.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <compare>
#include <map>
#include <memory>

namespace texel {

class ForwardPass : public Technique {
  public:
    ForwardPass(Context& ctx, SamplerCache& samplers);

    bool writesDisplay() const override { return true; }
    bool drawsBlended(const Material& material) const override {
        return forwardBlended(material);
    }

    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    // One graphics pass drawing `draws` into frame.hdr/depth, reading the shadow maps.
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

    // A pipeline's key: the material's choices its code depends on, and the frame's. Public
    // for tests.
    struct Variant {
        MaterialKey material;
        FrameVariant frame;
        ForwardMaterial::Key forward;
        // The draw's transform mirrors (det < 0): its triangles wind the other way (glTF 2.0
        // 3.7.4), so the culled face and gl_FrontFacing's meaning swap.
        bool mirrored = false;
        auto operator<=>(const Variant&) const = default;
    };
    static Variant variantOf(const Material& material, const FrameVariant& frame,
                             bool mirrored = false);
    size_t pipelineCount() const { return pipelines_.size(); }

  private:
    // One draw's choices, resolved by prepare().
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        MaterialSampling material;
        VkSampler occlusionSampler = VK_NULL_HANDLE, emissiveSampler = VK_NULL_HANDLE;
        ForwardMaterial forward;
    };
    Pipeline createPipeline(const Variant& variant) const;
    static std::vector<DescriptorBinding> forwardBindings();
    Context& ctx_;
    mutable PipelineVariants<Variant> pipelines_;
    MaterialSamplers materialSamplers_;
    VkSampler solidSampler_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
