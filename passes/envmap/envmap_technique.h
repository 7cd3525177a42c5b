#pragma once
// technique = "envmap": a mirror-like surface reflecting the scene's environment (Blinn and
// Newell; shaders/envmap/envmap.frag.glsl), looked up in the cube, the lat-long map or the
// sphere map (env_lookup), weighted by Fresnel (none or Schlick) and env_mix over the lit base
// colour of the material module (passes/envmap/env_reflection.h, shared with "embm"). Needs
// the scene's [environment].
#include "engine/render/pipeline.h"
#include "passes/envmap/env_reflection.h"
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
        EnvReflectionKey env;
        MaterialKey material;
        FrameVariant frame;
        auto operator<=>(const Key&) const = default;
    };
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        MaterialSampling material;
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

// The environment alone (EnvReflectionKey::pure) reads no base colour nor lights: one material
// key and lighting variant for every such draw; the output format (direct display) stays.
FrameVariant pureReflectionVariant(FrameVariant variant);

} // namespace texel
