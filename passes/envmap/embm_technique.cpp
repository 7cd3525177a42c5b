#include "passes/envmap/embm_technique.h"

#include "engine/core/error.h"
#include "passes/envmap/environment_map.h"
#include "passes/envmap/envmap_technique.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "passes/height/height_field.h"
#include "shaders/bump/bump.vert.h"
#include "shaders/envmap/embm.frag.h"

namespace texel {

std::vector<ParamDecl> embmParams() {
    std::vector<ParamDecl> params = bumpHeightParams();
    for (ParamDecl& d : envReflectionParams())
        params.push_back(std::move(d));
    return params;
}

EmbmTechnique::EmbmTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers) {}

Pipeline EmbmTechnique::createPipeline(const Key& key, const std::string& heightName) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    for (const DescriptorBinding& b : bumpSurfaceDescriptorBindings())
        bindings.push_back(b);
    for (const DescriptorBinding& b :
         environmentDescriptorBindings(VK_SHADER_STAGE_FRAGMENT_BIT, kEmbmEnvironmentBinding))
        bindings.push_back(b);
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "embm " + heightName + " " + envReflectionName(key.env) + " " + key.material.name(),
        {{spirvOf(spv_bump_bump_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_envmap_embm_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        bindings, sizeof(EmbmConstants), key.frame);
    specializeBumpSurface(desc.specialization, key.surface);
    specializeEnvReflection(desc.specialization, key.env);
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void EmbmTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                            const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        checkEnvironmentPresent(scene, i, "embm");
        try {
            checkBumpDraw(scene, i, "embm");
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
        const MeshInstance& mesh = *scene.draws()[i].instance;
        const Material& m = mesh.material;
        const EnvReflectionKey env = envReflectionKeyOf(m);
        // The environment alone still needs the base material's solid texture for
        // height = "solid" (MATERIAL_SOLID): keep the material key then.
        const bool solid = heightFieldKind(m) == kSolidHeightKind;
        const Key key{bumpSurfaceKeyOf(mesh), env,
                      env.pure && !solid ? MaterialKey{} : MaterialKey::of(m),
                      env.pure ? pureReflectionVariant(variant) : variant};
        Resolved r;
        r.pipeline =
            &pipelines_.prepare(key, [&] { return createPipeline(key, heightFieldName(m)); });
        r.material = materialSamplers_.resolve(m, scene.draws()[i]);
        const EnvReflectionValues v = envReflectionValuesOf(m);
        r.params = glm::vec4(float(m.params.number("height_scale")), v.f0, v.envMix, v.roughness);
        resolved_.set(i, r);
    }
}

void EmbmTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                           std::span<const uint32_t> draws) const {
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, "embm");
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.pipeline;
        d.setConstants(EmbmConstants{scene.draws()[i].constants, s.params});
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        appendBumpSurfaceBindings(d.bindings, r, sampler_);
        appendEnvironmentBindings(d.bindings, frame.environment, kEmbmEnvironmentBinding);
    }
    addSurfacePass(graph, frame, scene, "embm", std::move(list));
}

} // namespace texel
