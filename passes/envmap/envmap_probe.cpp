#include "passes/envmap/envmap_probe.h"

#include "engine/core/error.h"
#include "passes/envmap/environment_map.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "passes/frame/view_culling.h"
#include "shaders/envmap/envmap_probe.frag.h"
#include "shaders/envmap/prefilter_ggx.comp.h"
#include "shaders/forward/mesh.vert.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace texel {
namespace {

// As EnvmapConstants (envmap_technique.h): the draw, then x f0, y env_mix, z roughness.
struct ProbeConstants {
    DrawConstants draw;
    glm::vec4 params;
};
static_assert(sizeof(ProbeConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

// The capture's near plane: inside the hidden mesh for any mesh larger than this, so nothing
// beside it is clipped.
constexpr float kCaptureNear = 0.02f;

const char* kLayerNames[6] = {"+X", "-X", "+Y", "-Y", "-Z", "+Z"}; // world, by layer

// The probe's uniforms in a buffer of the graph's, written by a transfer pass (per view, as the
// frame's own uniforms are: no host buffer shared between frames).
BufferHandle writeProbeUniforms(RenderGraph& graph, const std::string& name,
                                const ProbeUniforms& u) {
    struct Data {
        BufferHandle buffer;
    };
    const BufferHandle buffer =
        graph.createBuffer(name, {sizeof(ProbeUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT});
    return graph
        .addPass<Data>(
            "write " + name, PassKind::Transfer,
            [&](PassBuilder& b, Data& d) { d.buffer = b.write(buffer, Access::TransferDst); },
            [u](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                vkCmdUpdateBuffer(cmd, res.buffer(d.buffer), 0, sizeof(u), &u);
            })
        .buffer;
}

glm::vec3 boxCorner(const TechniqueParams& p, const std::string& which) {
    return {float(p.number(which + "_x")), float(p.number(which + "_y")),
            float(p.number(which + "_z"))};
}

} // namespace

std::vector<ParamDecl> envmapProbeParams() {
    std::vector<ParamDecl> params = {
        boolParam("dynamic", false,
                  "true: reflect the scene around the mesh, rendered each frame from the mesh's "
                  "centre into the six faces of a cube map (six views, the mesh hidden; other "
                  "views show the environment on it), instead of the environment alone")
            .readWhen("env_lookup", {"cube"}),
        integerParam("dynamic_resolution", 8, 1024, 128,
                     "the dynamic cube map's face size in texels (mips and, for roughness > 0, "
                     "GGX-prefiltered levels of 32 samples a texel made each frame)")
            .readWhen("dynamic", {"true"}),
        boolParam("env_box", false,
                  "parallax correction (box projection): R is followed from the point to the "
                  "box env_box_min..max (world space) and the cube read towards that exit from "
                  "its capture centre (the mesh's centre when dynamic, else the origin)")
            .readWhen("env_lookup", {"cube"}),
    };
    for (const char* corner : {"min", "max"})
        for (const char* axis : {"x", "y", "z"}) {
            const std::string name = std::string("env_box_") + corner + "_" + axis;
            params.push_back(numberParam(name, -1e4, 1e4, corner[1] == 'i' ? -10.0 : 10.0,
                                         std::string("the parallax-correction box's ") + corner +
                                             " corner, world " + axis)
                                 .readWhen("env_box", {"true"}));
        }
    return params;
}

bool isEnvmapProbe(const Material& m) {
    return m.params.flag("dynamic") || m.params.flag("env_box");
}

ViewCamera cubeLayerView(glm::vec3 centre, int layer, float near, float far) {
    return reflectedView(cubeFaceView(centre, layer, near, far), glm::vec4(0, 0, 1, -centre.z));
}

EnvmapProbes::EnvmapProbes(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers),
      mips_(std::make_unique<MipGenerator>(ctx)) {
    ComputePipelineDesc d;
    d.name = "envmap dynamic cube GGX prefilter";
    d.shader = {spirvOf(spv_envmap_prefilter_ggx_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantBytes = 16;
    prefilter_ = createComputePipeline(ctx, d);
}

EnvmapProbes::~EnvmapProbes() = default;

ImageDesc EnvmapProbes::cubeDesc(uint32_t size, const FrameVariant& variant) const {
    // The views' colour format: every surface pipeline of the frame draws into it.
    ImageDesc desc{ImageKind::Cube, variant.colorFormat(), size, size};
    desc.mipLevels = fullMipCount(size, size);
    MipGenerator::prepareImage(desc);
    return desc;
}

Pipeline EnvmapProbes::createPipeline(const Key& key) const {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    for (const DescriptorBinding& b : environmentDescriptorBindings())
        bindings.push_back(b);
    bindings.push_back(
        {kProbeBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT});
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        std::string("envmap probe") + (key.dynamic ? " dynamic" : "") + (key.box ? " box " : " ") +
            envReflectionName(key.env) + " " + key.material.name(),
        {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_envmap_envmap_probe_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        bindings, sizeof(ProbeConstants), key.variant);
    specializeEnvReflection(desc.specialization, key.env);
    desc.specialization.set(1, key.dynamic);
    desc.specialization.set(2, key.box);
    key.material.specialize(desc.specialization);
    return createGraphicsPipeline(ctx_, desc);
}

void EnvmapProbes::prepare(const GpuScene& scene, uint32_t i, const FrameVariant& variant) const {
    const Material& m = scene.draws()[i].instance->material;
    const TechniqueParams& p = m.params;
    EnvReflectionKey env = envReflectionKeyOf(m);
    env.lookup = 0; // dynamic and env_box are read for the cube lookup only
    const bool pure = env.pure;
    // Lit pipelines follow the frame's shadows; the colour format is the views'.
    FrameVariant v;
    v.shadows = pure ? false : variant.shadows;
    v.display = variant.display;
    Key key{env, p.flag("dynamic"), p.flag("env_box"), pure ? MaterialKey{} : MaterialKey::of(m),
            v};
    Resolved r;
    r.pipeline = &pipelines_.prepare(key, [&] { return createPipeline(key); });
    if (key.dynamic) {
        Key nested = key;
        nested.dynamic = false;
        nested.box = false;
        r.nested = &pipelines_.prepare(nested, [&] { return createPipeline(nested); });
        r.size = uint32_t(p.integer("dynamic_resolution"));
        // The cube's mip pipelines are made on first use: record a chain into a graph that
        // never runs, so none is made on a frame's path.
        RenderGraph warm;
        const ImageDesc desc = cubeDesc(r.size, variant);
        mips_->record(warm, warm.createImage("warm-up", desc), desc, MipFilter::Box, "warm-up");
    }
    r.material = materialSamplers_.resolve(m, scene.draws()[i]);
    const EnvReflectionValues values = envReflectionValuesOf(m);
    r.params = glm::vec4(values.f0, values.envMix, values.roughness, 0);
    r.box = key.box;
    if (r.box) {
        r.boxMin = boxCorner(p, "env_box_min");
        r.boxMax = boxCorner(p, "env_box_max");
        if (!glm::all(glm::lessThan(r.boxMin, r.boxMax)))
            throw InputError("'mesh." + std::to_string(i) +
                             ".material': env_box_min must be below env_box_max on every axis");
    }
    resolved_.set(i, r);
    owned_.insert(i);
}

ImageHandle EnvmapProbes::recordCube(RenderGraph& graph, FrameResources& frame,
                                     const GpuScene& scene, uint32_t i, const Resolved& r,
                                     ImageHandle* prefiltered) const {
    const glm::vec3 centre = glm::vec3(scene.draws()[i].constants.model[3]);
    const std::string name = frame.passName("envmap " + std::to_string(i) + " cube");
    const ImageDesc desc = cubeDesc(r.size, frame.variant);
    ImageHandle cube = graph.createImage(name, desc);
    for (int layer = 0; layer < 6; ++layer) {
        ViewDesc view;
        view.name = name + " " + kLayerNames[layer];
        view.camera = cubeLayerView(centre, layer, kCaptureNear, frame.camera.far);
        view.extent = {r.size, r.size};
        view.color = cube;
        view.layer = uint32_t(layer);
        // Per-face culling: the draws wholly outside this face's frustum are left out, so
        // their techniques record nothing for it (a face with none is just cleared).
        view.hidden = {i};
        hideDrawsOutsideView(view, scene);
        cube = frame.recordView(graph, view).color;
    }
    cube = mips_->record(graph, cube, desc, MipFilter::Box, name);
    if (!prefiltered) return cube;

    // The GGX levels, as the scene's environment has them (environment_map.h): level k at
    // roughness k / (levels - 1), down to 8x8 faces.
    ImageDesc roughDesc{ImageKind::Cube, VK_FORMAT_R16G16B16A16_SFLOAT, r.size, r.size};
    const uint32_t toEight = desc.mipLevels > 3 ? desc.mipLevels - 3 : 1;
    roughDesc.mipLevels = std::min(kPrefilteredLevels, toEight);
    ImageHandle rough = graph.createImage(name + " prefiltered", roughDesc);
    const uint32_t levels = roughDesc.mipLevels;
    struct Data {
        ImageHandle src, dst;
    };
    for (uint32_t k = 0; k < levels; ++k) {
        struct Push {
            int32_t size, sourceSize, sampleCount;
            float roughness;
        } push{int32_t(mipSize(r.size, k)), int32_t(r.size), int32_t(kDynamicPrefilterSamples),
               levels > 1 ? float(k) / float(levels - 1) : 0.0f};
        const Pipeline* pipeline = &prefilter_;
        const VkSampler sampler = frame.environment.cubeSampler;
        rough = graph
                    .addPass<Data>(
                        name + " GGX level " + std::to_string(k), PassKind::Compute,
                        [&](PassBuilder& b, Data& d) {
                            d.src = b.sample(cube, VK_SHADER_STAGE_COMPUTE_BIT);
                            d.dst = b.storageWrite(rough, Subresource::mip(k));
                        },
                        [pipeline, sampler, push, k](const PassResources& res, const Data& d,
                                                     VkCommandBuffer cmd) {
                            pipeline->bind(cmd);
                            VkDescriptorImageInfo in{sampler, res.view(d.src),
                                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                            VkDescriptorImageInfo out{VK_NULL_HANDLE, res.storageView(d.dst, k),
                                                      VK_IMAGE_LAYOUT_GENERAL};
                            VkWriteDescriptorSet writes[] = {
                                imageWrite(0, &in),
                                imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                            pipeline->push(cmd, writes);
                            pipeline->pushConstants(cmd, push);
                            const uint32_t groups = (uint32_t(push.size) + 7) / 8;
                            vkCmdDispatch(cmd, groups, groups, 6);
                        })
                    .dst;
    }
    *prefiltered = rough;
    return cube;
}

void EnvmapProbes::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                          std::span<const uint32_t> draws) const {
    const EnvironmentResources& env = frame.environment;
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, "envmap");
        // One level deep: a dynamic mesh seen in another view reflects the environment.
        const bool dynamic = s.size > 0 && frame.recordView;
        ImageHandle cube = env.cube, prefiltered = env.prefiltered;
        ProbeUniforms u;
        u.boxMin = glm::vec4(s.boxMin, 0);
        u.boxMax = glm::vec4(s.boxMax, 0);
        if (dynamic) {
            cube = recordCube(graph, frame, scene, i, s, s.params.z > 0 ? &prefiltered : nullptr);
            u.centre = glm::vec4(glm::vec3(scene.draws()[i].constants.model[3]),
                                 float(graph.imageDesc(prefiltered).mipLevels - 1));
        }
        const BufferHandle probe =
            writeProbeUniforms(graph, frame.passName("envmap " + std::to_string(i) + " probe"), u);
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.size > 0 && !dynamic ? s.nested : s.pipeline;
        d.setConstants(ProbeConstants{scene.draws()[i].constants, s.params});
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        // The environment's bindings, the cube (and its prefiltered levels) the probe's.
        EnvironmentResources probeEnv = env;
        probeEnv.cube = cube;
        probeEnv.prefiltered = prefiltered;
        appendEnvironmentBindings(d.bindings, probeEnv, kEnvironmentBinding);
        d.bindings.push_back(SurfaceBinding::uniform(kProbeBinding, probe, sizeof(ProbeUniforms)));
    }
    addSurfacePass(graph, frame, scene, "envmap probe", std::move(list));
}

} // namespace texel
