#pragma once
// technique = "envmap": a mirror-like surface reflecting the scene's environment (Blinn and
// Newell; shaders/envmap/envmap.frag.glsl), looked up in the cube, the lat-long map or the
// sphere map (env_lookup), weighted by Fresnel (none or Schlick) and env_mix over the lit base
// colour of the material module. Needs the scene's [environment].
#include "engine/render/pipeline.h"
#include "passes/envmap/envmap_probe.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <compare>

namespace texel {

// Its material parameters: env_lookup, fresnel, f0, roughness, env_mix, and the probes'
// (envmapProbeParams: dynamic cube maps, parallax correction).
std::vector<ParamDecl> envmapParams();

struct EnvmapConstants {
    DrawConstants draw;
    glm::vec4 params; // x f0, y env_mix, z roughness
};
static_assert(sizeof(EnvmapConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

class EnvmapTechnique : public Technique {
  public:
    EnvmapTechnique(Context& ctx, SamplerCache& samplers);
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    struct Key {
        int lookup = 0, fresnel = 0;
        bool rough = false; // roughness > 0: the prefiltered cube (ROUGH)
        bool pure = false;  // fresnel none, env_mix 1: the environment alone (PURE)
        MaterialKey material;
        bool shadows = true;
        auto operator<=>(const Key&) const = default;
    };
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        VkSampler baseSampler = VK_NULL_HANDLE;
        glm::vec4 params{0};
    };
    Pipeline createPipeline(const Key& key) const;
    Context& ctx_;
    EnvmapProbes probes_; // the draws with dynamic or env_box (envmap_probe.h)
    VkSampler sampler_;
    MaterialSamplers materialSamplers_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
