#include "passes/envmap/background_pass.h"

#include "passes/envmap/background_level.h"
#include "passes/envmap/environment_map.h"
#include "shaders/envmap/background.frag.h"
#include "shaders/envmap/background.vert.h"
#include "shaders/envmap/background_ray.frag.h"
#include "shaders/envmap/background_ray.vert.h"

namespace texel {
namespace {

// background.frag.glsl's envCubeLayers, after the environment's bindings 6-10.
constexpr uint32_t kCubeLayersBinding = 11;

} // namespace

BackgroundPass::BackgroundPass(Context& ctx, BackgroundMeasurement measurement)
    : ctx_(ctx), measurement_(measurement) {}

Pipeline BackgroundPass::createPipeline(const FrameVariant& variant, bool ray) const {
    GraphicsPipelineDesc desc;
    const bool display = variant.display != VK_FORMAT_UNDEFINED;
    desc.name = std::string("environment background") + (ray ? " (rays)" : "") +
                (display ? " (display)" : "");
    if (ray)
        desc.shaders = {{spirvOf(spv_envmap_background_ray_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_envmap_background_ray_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    else
        desc.shaders = {{spirvOf(spv_envmap_background_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_envmap_background_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT}};
    // The environment's uniforms (the rotation) are read by the vertex stage too.
    for (const DescriptorBinding& b :
         environmentDescriptorBindings(VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT))
        desc.bindings.push_back(b);
    desc.bindings.push_back({kCubeLayersBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                             VK_SHADER_STAGE_FRAGMENT_BIT});
    desc.colorFormats = {variant.colorFormat()};
    desc.depthFormat = kDepthFormat;
    // The Background stage is a view's first: its depth is the cleared far plane everywhere, so
    // a test of the faces' depth 1 against it (LESS_OR_EQUAL) would pass at every pixel.
    // The pass still clears the view's depth for the stages after it.
    desc.depthTest = false;
    desc.depthWrite = false;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.specialization.set(kDisplayConstantId, display);
    return createGraphicsPipeline(ctx_, desc);
}

void BackgroundPass::prepare(const FrameVariant& variant) {
    facePipelines_.prepare(variant.colorFormat(), [&] { return createPipeline(variant, false); });
    if (measurement_.rays)
        rayPipelines_.prepare(variant.colorFormat(), [&] { return createPipeline(variant, true); });
}

void BackgroundPass::record(RenderGraph& graph, FrameResources& view) const {
    if (!view.environment.present()) return;
    struct Data {
        ImageHandle color, depth;
        BufferHandle uniforms;
    };
    const EnvironmentResources env = view.environment;
    // Level 0 alone where this view magnifies the faces everywhere (the same picture, a cheaper
    // tap: background_level.h), else every level.
    const bool levelZero =
        backgroundMagnified(view.camera.viewProj(), view.extent, env.faceSize, env.rotation);
    const bool ray = levelZero && measurement_.rays;
    const Pipeline* pipeline = &(ray ? rayPipelines_ : facePipelines_)
                                    .at(view.variant.colorFormat(), "environment background");
    const Data& data = graph.addPass<Data>(
        view.passName("environment background"), PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.color =
                measurement_.clear ? view.colorAttachment(b) : view.coveringColorAttachment(b);
            d.depth = view.depthAttachment(b);
            d.uniforms = b.read(view.uniforms, Access::UniformGraphics);
            readEnvironment(b, env);
        },
        [pipeline, env, levelZero, ray](const PassResources& res, const Data& d,
                                        VkCommandBuffer cmd) {
            pipeline->bind(cmd);
            VkDescriptorBufferInfo frame{res.buffer(d.uniforms), 0, VK_WHOLE_SIZE};
            const EnvironmentWrites e(res, env);
            std::vector<VkWriteDescriptorSet> writes = {bufferWrite(0, &frame)};
            writes.insert(writes.end(), std::begin(e.writes), std::end(e.writes));
            // The cube's faces as a 2D array (sampled in the fragment stage: readEnvironment).
            const VkDescriptorImageInfo faces{
                env.cubeSampler, levelZero ? res.mipView(env.cube, 0) : res.arrayView(env.cube),
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            writes.push_back(imageWrite(kCubeLayersBinding, &faces));
            pipeline->push(cmd, writes);
            // One triangle over the viewport, or six faces of two triangles each.
            vkCmdDraw(cmd, ray ? 3 : 36, 1, 0, 0);
        });
    view.hdr = data.color;
    view.depth = data.depth;
}

} // namespace texel
