#pragma once
// The bump technique (Blinn 1978, the lecture's "几何纹理之法向扰动法"): lighting with the normal
// of the surface moved F(u, v) along its normal, from exactly the lecture's formula
// N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N), while the geometry (silhouette, shadow, depth)
// stays the mesh's. Height fields are built-in functions with exact derivatives
// (shaders/common/height_fields.glsl); Pu, Pv are exact for the built-in plane, sphere and torus
// and come from the mesh's tangent frame otherwise (shaders/bump/bump.frag.glsl).
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/technique.h"

#include <map>
#include <memory>

namespace texel {

// Its material parameters (TechniqueParams): height, height_scale, height_bias, bump_view.
std::vector<ParamDecl> bumpParams();
// Refuses a mesh whose mapping is not uv or whose base texture is not filtered trilinearly.
void checkBumpMesh(const MeshInstance& mesh);

// DrawConstants followed by the technique's vec4 (frame.glsl, TEXEL_DRAW_TECHNIQUE_VEC4).
struct BumpConstants {
    DrawConstants draw;
    glm::vec4 height; // x height_scale, y height_bias
};
static_assert(sizeof(BumpConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

class BumpTechnique : public Technique {
  public:
    BumpTechnique(Context& ctx, SamplerCache& samplers);
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A variant per (surface, height function, base texture function, view) in use.
    static int variantOf(const MeshInstance& mesh, const FrameVariant& variant);
    Pipeline createPipeline(const MeshInstance& mesh, const FrameVariant& variant) const;
    Context& ctx_;
    VkSampler sampler_;
    mutable PipelineVariants<int> pipelines_;
};

} // namespace texel
