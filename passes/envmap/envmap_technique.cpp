#include "passes/envmap/envmap_technique.h"

#include "engine/core/error.h"
#include "passes/envmap/environment_map.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/envmap/envmap.frag.h"
#include "shaders/forward/mesh.vert.h"

namespace texel {
namespace {

const std::vector<std::string> kLookups = {"cube", "latlong", "spheremap"};
const std::vector<std::string> kFresnel = {"none", "schlick"};

} // namespace

std::vector<ParamDecl> envmapParams() {
    std::vector<ParamDecl> params = {
        choiceParam("env_lookup", kLookups,
                    "where the reflected direction R = reflect(-V, N) is looked up: the cube map, "
                    "the latitude-longitude map, or the sphere map (a mirror ball made from the "
                    "cube; coarser towards its rim, -z)"),
        choiceParam("fresnel", kFresnel,
                    "the reflection's weight: none (1), or Schlick's f0 + (1 - f0)(1 - N.V)^5"),
        numberParam("f0", 0, 1, 0.04,
                    "Schlick's reflectance at normal incidence (fresnel = \"schlick\")"),
        specialized(
            numberParam("roughness", 0, 1, 0,
                        "0: a perfect mirror; above, the environment over a GGX lobe of alpha = "
                        "roughness^2 about R, from the cube prefiltered per level "
                        "(importance-sampled, 128 samples a texel; levels at roughness 0, 0.2, "
                        ".. 1, fewer for faces under 256^2, interpolated)"))
            .readWhen("env_lookup", {"cube"}),
        // Specialized: 1 with fresnel none is the pipeline that computes no base colour.
        specialized(numberParam("env_mix", 0, 1, 1,
                                "the reflection over the lit base colour: mix(lit, environment, "
                                "env_mix * fresnel); 1 with fresnel none shows the environment "
                                "alone")),
    };
    for (ParamDecl& d : envmapProbeParams())
        params.push_back(std::move(d));
    return params;
}

EnvmapTechnique::EnvmapTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), probes_(ctx, samplers), sampler_(samplers.get(SamplerDesc{})),
      materialSamplers_(ctx, samplers) {}

Pipeline EnvmapTechnique::createPipeline(const Key& key) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    for (const DescriptorBinding& b : environmentDescriptorBindings())
        bindings.push_back(b);
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "envmap " + kLookups[key.lookup] + (key.rough ? " rough " : " ") +
            (key.pure ? "pure " : "") + kFresnel[key.fresnel] + " " + key.material.name(),
        {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_envmap_envmap_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        bindings, sizeof(EnvmapConstants), FrameVariant{.shadows = key.shadows});
    desc.specialization.set(0, int32_t(key.lookup));
    desc.specialization.set(1, int32_t(key.fresnel));
    desc.specialization.set(2, key.rough);
    desc.specialization.set(3, key.pure);
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void EnvmapTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        if (!scene.scene().environment.present())
            throw InputError("'mesh." + std::to_string(i) +
                             "': technique 'envmap' reflects the scene's environment, and the "
                             "scene has no [environment]");
        const Material& m = scene.draws()[i].instance->material;
        if (isEnvmapProbe(m)) {
            probes_.prepare(scene, i, variant);
            continue;
        }
        probes_.forget(i);
        const float roughness = float(m.params.number("roughness"));
        const int fresnel = m.params.choiceIndex("fresnel", kFresnel);
        const bool pure = fresnel == 0 && m.params.number("env_mix") == 1.0;
        // The environment alone reads no base colour nor lights: one key for every material.
        const Key key{m.params.choiceIndex("env_lookup", kLookups),
                      fresnel,
                      roughness > 0,
                      pure,
                      pure ? MaterialKey{} : MaterialKey::of(m),
                      pure ? false : variant.shadows};
        Resolved r;
        r.pipeline = &pipelines_.prepare(key, [&] { return createPipeline(key); });
        r.baseSampler = materialSamplers_.of(m);
        r.params = glm::vec4(float(m.params.number("f0")), float(m.params.number("env_mix")),
                             roughness, 0);
        resolved_.set(i, r);
    }
}

void EnvmapTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    const EnvironmentResources& env = frame.environment;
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
        d.bindings = materialBindings(r, s.baseSampler, sampler_);
        d.bindings.push_back(SurfaceBinding::uniform(kEnvironmentBinding, env.uniforms,
                                                     sizeof(EnvironmentUniforms)));
        d.bindings.push_back(
            SurfaceBinding::sampled(kEnvironmentBinding + 1, env.cube, env.cubeSampler));
        d.bindings.push_back(
            SurfaceBinding::sampled(kEnvironmentBinding + 2, env.latLong, env.mapSampler));
        d.bindings.push_back(
            SurfaceBinding::sampled(kEnvironmentBinding + 3, env.sphereMap, env.mapSampler));
        d.bindings.push_back(
            SurfaceBinding::sampled(kEnvironmentBinding + 4, env.prefiltered, env.cubeSampler));
    }
    if (!probes.empty()) probes_.record(graph, frame, scene, probes);
    if (!list.empty()) addSurfacePass(graph, frame, scene, "envmap", std::move(list));
}

} // namespace texel
