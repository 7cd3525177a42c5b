#pragma once
// The facets technique: flat shading by each triangle's own normal, lit (with shadows) or shown
// as a colour. A second surface technique beside forward: it shows per-mesh techniques in one
// frame (the `compose` scene) and is a debugging view of the geometry a mesh really has.
#include "engine/render/pipeline.h"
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
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A pipeline per (view, shadows) (facets.frag.glsl's VIEW, lighting.glsl's TEXEL_SHADOWS).
    const Pipeline& pipelineFor(const Material& material, const FrameVariant& variant) const;
    Context& ctx_;
    mutable std::map<std::pair<int, bool>, std::unique_ptr<Pipeline>> pipelines_;
};

} // namespace texel
