#pragma once
// technique = "embm": environment map + bump map (the lecture's two "Environment map + bump
// map" figures). The view ray reflected off bump's perturbed normal, the lecture's exact
// N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N) (passes/bump/bump_surface.h, the same shader code
// "bump" lights with), looks up the scene's environment as "envmap" does
// (passes/envmap/env_reflection.h: lookup, Fresnel, roughness, env_mix). On any mesh bump
// supports (the built-in shapes' exact frames, the teapot's patches, OBJ tangent frames).
// Needs the scene's [environment].
#include "engine/render/pipeline.h"
#include "passes/bump/bump_surface.h"
#include "passes/envmap/env_reflection.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <compare>

namespace texel {

// Where embm binds the environment: after bump's height image (6) and patches (7).
constexpr uint32_t kEmbmEnvironmentBinding = 8;

// Its material parameters: bump's height, height_scale, height_bias, then envmap's
// env_lookup, fresnel, f0, roughness, env_mix.
std::vector<ParamDecl> embmParams();

// DrawConstants followed by the technique's vec4 (frame.glsl, TEXEL_DRAW_TECHNIQUE_VEC4); x is
// height_scale where bump_normal.glsl reads it.
struct EmbmConstants {
    DrawConstants draw;
    glm::vec4 params; // x height_scale, y f0, z env_mix, w roughness
};
static_assert(sizeof(EmbmConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

class EmbmTechnique : public Technique {
  public:
    EmbmTechnique(Context& ctx, SamplerCache& samplers);
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A variant per (surface, height function, reflection, material) in use.
    struct Key {
        BumpSurfaceKey surface;
        EnvReflectionKey env;
        MaterialKey material;
        FrameVariant frame;
        auto operator<=>(const Key&) const = default;
    };
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        MaterialSampling material;
        glm::vec4 params{0}; // EmbmConstants::params
    };
    Pipeline createPipeline(const Key& key, const std::string& heightName) const;
    Context& ctx_;
    VkSampler sampler_; // the height image's (trilinear)
    MaterialSamplers materialSamplers_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
