#include "passes/shadow/shadow_pass.h"

#include "engine/core/error.h"
#include "engine/render/shadow_fit.h"
#include "passes/frame/mesh_draw.h"
#include "shaders/shadow/depth.vert.h"

#include <algorithm>
#include <cstddef>
#include <string>

namespace texel {

ShadowPlan planShadows(const Scene& scene, const Bounds& worldBounds) {
    ShadowPlan plan;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (!l.shadow) continue;
        ShadowPlan::Caster c{int(i), l.type == Light::Type::Point, plan.layerCount, {},
                             l.shadowSlopeBias, l.shadowConstantBias, l.shadowPcf};
        if (c.point) {
            const auto faces = fitPointShadow(l.position, worldBounds);
            c.faces.assign(faces.begin(), faces.end());
        } else {
            c.faces = {fitDirectionalShadow(l.direction, worldBounds)};
        }
        plan.layerCount += uint32_t(c.faces.size());
        plan.casters.push_back(c);
        plan.size = std::max(plan.size, l.shadowMapSize);
    }
    return plan;
}

void applyShadowPlan(const ShadowPlan& plan, FrameUniforms& u) {
    for (const ShadowPlan::Caster& c : plan.casters) {
        for (size_t f = 0; f < c.faces.size(); ++f)
            u.shadowLayerViewProj[c.firstLayer + f] = c.faces[f];
        u.shadow[c.light] = glm::vec4(float(c.firstLayer), float((c.pcf - 1) / 2),
                                      1.0f / float(plan.size), c.point ? 1.0f : 0.0f);
    }
}

ShadowPass::ShadowPass(Context& ctx, SamplerCache& samplers) : ctx_(ctx) {
    SamplerDesc s;
    // Each tap a bilinear 2x2 comparison where the device can filter the depth format (Vulkan
    // does not guarantee it for D32_SFLOAT); one comparison per tap otherwise.
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), kDepthFormat, &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    s.maxLod = 0.0f;
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    s.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE; // depth 1: outside the map is lit
    s.compareEnable = true;
    s.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    sampler_ = samplers.get(s);
}

const Pipeline& ShadowPass::pipelineFor(float slope, float constant) const {
    auto& slot = pipelines_[{slope, constant}];
    if (slot) return *slot;
    GraphicsPipelineDesc desc;
    desc.name = "shadow caster";
    desc.shaders = {{spirvOf(spv_shadow_depth_vert), VK_SHADER_STAGE_VERTEX_BIT}};
    desc.pushConstantBytes = sizeof(glm::mat4);
    desc.vertices.stride = sizeof(Vertex);
    desc.vertices.attributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))}};
    desc.depthFormat = kDepthFormat;
    // Both faces cast: planes and open meshes have no back to cull.
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthBias.enable = true;
    desc.depthBias.slope = slope;
    desc.depthBias.constant = constant;
    slot = std::make_unique<Pipeline>(createGraphicsPipeline(ctx_, desc));
    return *slot;
}

const Pipeline& ShadowPass::preparedFor(float slope, float constant) const {
    const auto it = pipelines_.find({slope, constant});
    if (it == pipelines_.end())
        throw Error("shadow pass: no caster pipeline for depth bias (" + std::to_string(slope) +
                    ", " + std::to_string(constant) + "); prepare() was not given this plan");
    return *it->second;
}

void ShadowPass::prepare(const ShadowPlan& plan, Allocator& allocator) const {
    for (const ShadowPlan::Caster& c : plan.casters)
        pipelineFor(c.slopeBias, c.constantBias);
    if (!plan.empty() || noShadows_) return;
    // Without casters every frame binds one 1x1 layer of depth 1 (every lookup lit; shaders
    // skip it then, TEXEL_SHADOWS = false): cleared once here instead of a pass every frame.
    ImageDesc desc{ImageKind::Array2D, kDepthFormat, 1, 1};
    desc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    noShadows_ = std::make_unique<Image>(allocator, desc, "shadow maps (none)");
    RenderGraph graph;
    struct Data {
        ImageHandle map;
    };
    const ImageHandle map = graph.importImage(noShadows_->name(), external(*noShadows_));
    const Data& cleared = graph.addPass<Data>(
        "clear shadow maps (none)", PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.map = b.depthAttachment(map, AttachmentLoad::clearDepth(1.0f));
        },
        [](const PassResources&, const Data&, VkCommandBuffer) {});
    graph.exportImage(cleared.map, Access::SampledFragment);
    graph.run(ctx_, allocator);
}

void ShadowPass::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                        const ShadowPlan& plan, const ShadowCasters& casters) const {
    frame.shadowSampler = sampler_;
    if (plan.empty()) {
        if (!noShadows_) throw Error("shadow pass: record() before prepare() of an empty plan");
        frame.shadowMaps = graph.importImage(noShadows_->name(), external(*noShadows_),
                                             ImageState::after(Access::SampledFragment));
        return;
    }
    ImageDesc desc{ImageKind::Array2D, kDepthFormat, plan.size, plan.size};
    desc.layers = plan.layerCount;
    ImageHandle maps = graph.createImage("shadow maps", desc);
    struct Data {
        ImageHandle map;
        std::vector<DrawResources> draws;
    };
    static const char* kFaces[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    for (const ShadowPlan::Caster& c : plan.casters) {
        const Pipeline& pipeline = preparedFor(c.slopeBias, c.constantBias);
        for (uint32_t f = 0; f < c.faces.size(); ++f) {
            const uint32_t layer = c.firstLayer + f;
            std::vector<glm::mat4> mvp;
            for (uint32_t i : casters.meshDraws)
                mvp.push_back(c.faces[f] * scene.draws()[i].constants.model);
            const std::string name = "shadow map light " + std::to_string(c.light) +
                                     (c.point ? std::string(" face ") + kFaces[f] : "");
            const Data& data = graph.addPass<Data>(
                name, PassKind::Graphics,
                [&](PassBuilder& b, Data& d) {
                    d.map = b.depthAttachment(maps, AttachmentLoad::clearDepth(1.0f), layer);
                    for (uint32_t i : casters.meshDraws) {
                        readMesh(b, frame.scene.draws[i]);
                        d.draws.push_back(frame.scene.draws[i]);
                    }
                },
                [&scene, &pipeline, mvp, indices = casters.meshDraws](
                    const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                    pipeline.bind(cmd);
                    for (size_t k = 0; k < indices.size(); ++k) {
                        pipeline.pushConstants(cmd, mvp[k]);
                        drawMesh(cmd, res, d.draws[k], scene.draws()[indices[k]]);
                    }
                });
            maps = data.map;
            ShadowTarget target{&maps, layer, c.faces[f], {plan.size, plan.size}};
            target.slopeBias = c.slopeBias;
            target.constantBias = c.constantBias;
            for (const auto& [technique, draws] : casters.own)
                technique->recordShadow(graph, target, frame, scene, draws);
        }
    }
    frame.shadowMaps = maps;
}

} // namespace texel
