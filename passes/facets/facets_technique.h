#pragma once
// The facets technique: flat shading by each triangle's own normal, lit (with shadows) or shown
// as a colour. A second surface technique beside forward: it shows per-mesh techniques in one
// frame (the `compose` scene) and is a debugging view of the geometry a mesh really has.
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/technique.h"

#include <map>
#include <memory>
#include <utility>

namespace texel {

// Its material parameters (TechniqueParams): facets_view.
std::vector<ParamDecl> facetsParams();

class FacetsTechnique : public Technique {
  public:
    FacetsTechnique(Context& ctx, SamplerCache& samplers);
    bool writesDisplay() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A pipeline per (view, frame variant) (facets.frag.glsl's VIEW, lighting.glsl's
    // constants): the normals view is unlit, so shadows do not change its code.
    static std::pair<int, FrameVariant> variantOf(const Material& material,
                                                  const FrameVariant& variant);
    Pipeline createPipeline(const std::pair<int, FrameVariant>& key) const;
    Context& ctx_;
    mutable PipelineVariants<std::pair<int, FrameVariant>> pipelines_;
    mutable ResolvedDraws<const Pipeline*> resolved_; // each draw's pipeline, by prepare()
};

} // namespace texel
