#include "passes/envmap/envmap_technique.h"

#include "engine/core/error.h"
#include "passes/envmap/environment_map.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/envmap/envmap.frag.h"
#include "shaders/forward/mesh.vert.h"

namespace texel {

std::vector<ParamDecl> envmapParams() {
    std::vector<ParamDecl> params = envReflectionParams();
    // Dynamic cube maps and box projection (envmap_probe.h): envmap only, not embm.
    for (ParamDecl& d : envmapProbeParams())
        params.push_back(std::move(d));
    return params;
}

FrameVariant pureReflectionVariant(FrameVariant variant) {
    variant.shadows = false;
    variant.lights = -1;
    return variant;
}

EnvmapTechnique::EnvmapTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), probes_(ctx, samplers), sampler_(samplers.get(SamplerDesc{})),
      materialSamplers_(ctx, samplers) {}

Pipeline EnvmapTechnique::createPipeline(const Key& key) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    for (const DescriptorBinding& b : environmentDescriptorBindings())
        bindings.push_back(b);
    GraphicsPipelineDesc desc =
        surfacePipelineDesc("envmap " + envReflectionName(key.env) + " " + key.material.name(),
                            {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                             {spirvOf(spv_envmap_envmap_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
                            bindings, sizeof(EnvmapConstants), key.frame);
    specializeEnvReflection(desc.specialization, key.env);
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void EnvmapTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        checkEnvironmentPresent(scene, i, "envmap");
        const Material& m = scene.draws()[i].instance->material;
        if (isEnvmapProbe(m)) {
            probes_.prepare(scene, i, variant);
            continue;
        }
        probes_.forget(i);
        const EnvReflectionKey env = envReflectionKeyOf(m);
        const Key key{env, env.pure ? MaterialKey{} : MaterialKey::of(m),
                      env.pure ? pureReflectionVariant(variant) : variant};
        Resolved r;
        r.pipeline = &pipelines_.prepare(key, [&] { return createPipeline(key); });
        r.material = materialSamplers_.resolve(m, scene.draws()[i]);
        const EnvReflectionValues v = envReflectionValuesOf(m);
        r.params = glm::vec4(v.f0, v.envMix, v.roughness, 0);
        resolved_.set(i, r);
    }
}

void EnvmapTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    std::vector<uint32_t> probes;
    for (uint32_t i : draws) {
        if (probes_.owns(i)) {
            probes.push_back(i);
            continue;
        }
        const Resolved& s = resolved_.at(i, "envmap");
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.pipeline;
        d.setConstants(EnvmapConstants{scene.draws()[i].constants, s.params});
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        appendEnvironmentBindings(d.bindings, frame.environment, kEnvironmentBinding);
    }
    if (!probes.empty()) probes_.record(graph, frame, scene, probes);
    if (!list.empty()) addSurfacePass(graph, frame, scene, "envmap", std::move(list));
}

} // namespace texel
