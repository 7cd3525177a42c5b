#pragma once
// The bump technique (Blinn 1978, the lecture's "几何纹理之法向扰动法"): lighting with the normal
// of the surface moved F(u, v) along its normal, from exactly the lecture's formula
// N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N), while the geometry (silhouette, shadow, depth)
// stays the mesh's. Height fields are built-in functions with exact derivatives
// (shaders/common/height_fields.glsl); Pu, Pv are exact for the built-in plane, sphere and torus
// and come from the mesh's tangent frame otherwise (shaders/bump/bump.frag.glsl). The base
// colour is the material module's (passes/material): any mapping and filter, since only the
// tangent frame needs the mesh's uv.
#include "engine/render/pipeline.h"
#include "passes/bump/bump_surface.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <map>
#include <memory>

namespace texel {

// Its material parameters (TechniqueParams): height, height_scale, height_bias, bump_view.
std::vector<ParamDecl> bumpParams();

// DrawConstants followed by the technique's vec4 (frame.glsl, TEXEL_DRAW_TECHNIQUE_VEC4).
struct BumpConstants {
    DrawConstants draw;
    glm::vec4 height; // x height_scale, y height_bias
};
static_assert(sizeof(BumpConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

class BumpTechnique : public Technique {
  public:
    BumpTechnique(Context& ctx, SamplerCache& samplers);
    bool writesDisplay() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A variant per (surface, height function, view, material) in use.
    struct Key {
        BumpSurfaceKey surface;
        int view = 0;
        MaterialKey material;
        FrameVariant frame;
        auto operator<=>(const Key&) const = default;
    };
    // One draw's choices, resolved by prepare().
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        MaterialSampling material;
        glm::vec4 height{0.0f}; // BumpConstants::height
    };
    static Key keyOf(const MeshInstance& mesh, const FrameVariant& variant);
    Pipeline createPipeline(const Key& key, const std::string& heightName) const;
    Context& ctx_;
    VkSampler sampler_; // the height image's (trilinear)
    MaterialSamplers materialSamplers_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
