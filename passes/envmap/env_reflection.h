#pragma once
// What the reflecting techniques share (shaders/envmap/env_reflection.inc): "envmap" reflects
// off the mesh's normal, "embm" off bump's perturbed normal. The reflection's parameters
// (env_lookup, fresnel, f0, roughness, env_mix), its per-draw choices (specialization constants
// 10-13), its values, and the environment's five bindings at a technique's base.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "passes/frame/frame_resources.h"
#include "passes/frame/surface_draws.h"
#include "passes/technique.h"

#include <compare>
#include <string>
#include <vector>

namespace texel {

std::vector<ParamDecl> envReflectionParams();

// The pipeline's choices of env_reflection.inc.
struct EnvReflectionKey {
    int lookup = 0, fresnel = 0;
    bool rough = false; // roughness > 0: the prefiltered cube (ENV_ROUGH)
    bool pure = false;  // fresnel none, env_mix 1: the environment alone (ENV_PURE)
    auto operator<=>(const EnvReflectionKey&) const = default;
};
EnvReflectionKey envReflectionKeyOf(const Material& m);
// "cube rough schlick" and the like, for the pipeline's name.
std::string envReflectionName(const EnvReflectionKey& key);
void specializeEnvReflection(SpecializationConstants& s, const EnvReflectionKey& key);

// The shader's EnvReflection: (f0, env_mix, roughness).
struct EnvReflectionValues {
    float f0 = 0.04f, envMix = 1, roughness = 0;
};
EnvReflectionValues envReflectionValuesOf(const Material& m);

// InputError naming mesh `i` when the scene has no [environment].
void checkEnvironmentPresent(const GpuScene& scene, uint32_t i, const std::string& technique);
// A draw's five environment bindings from `base` (environmentDescriptorBindings' layout).
void appendEnvironmentBindings(std::vector<SurfaceBinding>& out, const EnvironmentResources& env,
                               uint32_t base);

} // namespace texel
