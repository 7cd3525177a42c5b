#pragma once
// The pattern technique: a decal pattern (solid, dome, box or an image;
// shaders/decal/patterns.inc)
// texture-mapped over the mesh's uv, tiled by uv_scale like the height fields. It is the
// "texture mapping" of the lecture's three ways of simulating surface detail (detail polygons,
// texture mapping, bump mapping) drawn side by side in the `detail-methods` scene, so the three
// show one pattern.
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/technique.h"

#include <map>
#include <memory>
#include <utility>

namespace texel {

// Its material parameters: pattern.
std::vector<ParamDecl> patternParams();

class PatternTechnique : public Technique {
  public:
    PatternTechnique(Context& ctx, SamplerCache& samplers);
    bool writesDisplay() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A pipeline per (pattern, frame variant).
    Pipeline createPipeline(int pattern, const FrameVariant& variant) const;
    Context& ctx_;
    VkSampler sampler_;
    mutable PipelineVariants<std::pair<int, FrameVariant>> pipelines_;
    mutable ResolvedDraws<const Pipeline*> resolved_; // each draw's pipeline, by prepare()
};

} // namespace texel
