#include "passes/envmap/env_reflection.h"

#include "engine/core/error.h"
#include "passes/envmap/environment_map.h"

namespace texel {
namespace {

const std::vector<std::string> kLookups = {"cube", "latlong", "spheremap"};
const std::vector<std::string> kFresnel = {"none", "schlick"};

} // namespace

std::vector<ParamDecl> envReflectionParams() {
    return {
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
}

EnvReflectionKey envReflectionKeyOf(const Material& m) {
    EnvReflectionKey key;
    key.lookup = m.params.choiceIndex("env_lookup", kLookups);
    key.fresnel = m.params.choiceIndex("fresnel", kFresnel);
    key.rough = m.params.number("roughness") > 0;
    key.pure = key.fresnel == 0 && m.params.number("env_mix") == 1.0;
    return key;
}

std::string envReflectionName(const EnvReflectionKey& key) {
    return kLookups[key.lookup] + (key.rough ? " rough " : " ") + (key.pure ? "pure " : "") +
           kFresnel[key.fresnel];
}

void specializeEnvReflection(SpecializationConstants& s, const EnvReflectionKey& key) {
    s.set(10, int32_t(key.lookup));
    s.set(11, int32_t(key.fresnel));
    s.set(12, key.rough);
    s.set(13, key.pure);
}

EnvReflectionValues envReflectionValuesOf(const Material& m) {
    return {float(m.params.number("f0")), float(m.params.number("env_mix")),
            float(m.params.number("roughness"))};
}

void checkEnvironmentPresent(const GpuScene& scene, uint32_t i, const std::string& technique) {
    if (!scene.scene().environment.present())
        throw InputError("'mesh." + std::to_string(i) + "': technique '" + technique +
                         "' reflects the scene's environment, and the scene has no "
                         "[environment]");
}

void appendEnvironmentBindings(std::vector<SurfaceBinding>& out, const EnvironmentResources& env,
                               uint32_t base) {
    out.push_back(SurfaceBinding::uniform(base, env.uniforms, sizeof(EnvironmentUniforms)));
    out.push_back(SurfaceBinding::sampled(base + 1, env.cube, env.cubeSampler));
    out.push_back(SurfaceBinding::sampled(base + 2, env.latLong, env.mapSampler));
    out.push_back(SurfaceBinding::sampled(base + 3, env.sphereMap, env.mapSampler));
    out.push_back(SurfaceBinding::sampled(base + 4, env.prefiltered, env.cubeSampler));
}

} // namespace texel
