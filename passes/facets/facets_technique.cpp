#include "passes/facets/facets_technique.h"

#include "engine/render/mesh_vertex_layout.h"
#include "passes/frame/mesh_draw.h"
#include "shaders/facets/facets.frag.h"
#include "shaders/forward/mesh.vert.h"

namespace texel {
namespace {

const std::vector<std::string> kViews = {"lit", "normals"};

int viewOf(const Material& m) {
    const std::string& v = m.params.choice("facets_view");
    return v == "normals" ? 1 : 0;
}

} // namespace

std::vector<ParamDecl> facetsParams() {
    ParamDecl view;
    view.name = "facets_view";
    view.type = ParamType::Choice;
    view.choices = kViews;
    view.defaultValue = std::string("lit");
    view.doc = "lit: the material colour, flat-shaded and lit; normals: the facet normal as a "
               "colour (n * 0.5 + 0.5)";
    return {view};
}

FacetsTechnique::FacetsTechnique(Context& ctx, SamplerCache&) : ctx_(ctx) {}

const Pipeline& FacetsTechnique::pipelineFor(const Material& material,
                                             const FrameVariant& variant) const {
    const int view = viewOf(material);
    // The normals view is unlit: shadows do not change its code.
    const bool shadows = view == 0 && variant.shadows;
    std::unique_ptr<Pipeline>& slot = pipelines_[{view, shadows}];
    if (slot) return *slot;
    GraphicsPipelineDesc desc;
    desc.name = "facets " + kViews[view] + (shadows ? "" : " unshadowed");
    desc.shaders = {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {spirvOf(spv_facets_facets_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.specialization.set(0, int32_t(view));
    specializeLighting(desc.specialization, FrameVariant{.shadows = shadows});
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                     shadowMapsBinding()};
    desc.pushConstantBytes = sizeof(DrawConstants);
    desc.vertices = meshVertexLayout();
    desc.colorFormats = {kHdrFormat};
    desc.depthFormat = kDepthFormat;
    desc.cullMode = VK_CULL_MODE_NONE; // open surfaces are seen from both sides
    slot = std::make_unique<Pipeline>(createGraphicsPipeline(ctx_, desc));
    return *slot;
}

void FacetsTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant& variant) const {
    for (uint32_t i : draws)
        pipelineFor(scene.draws()[i].instance->material, variant);
}

void FacetsTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    struct Data {
        ImageHandle color, depth, shadowMaps;
        BufferHandle frame;
        std::vector<DrawResources> draws;
    };
    std::vector<const Pipeline*> pipelines;
    for (uint32_t i : draws)
        pipelines.push_back(&pipelineFor(scene.draws()[i].instance->material, frame.variant));
    const Data& data = graph.addPass<Data>(
        "facets", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.color = b.colorAttachment(frame.hdr, frame.colorLoad());
            out.depth = b.depthAttachment(frame.depth, frame.depthLoad());
            out.frame = b.read(frame.uniforms, Access::UniformGraphics);
            out.shadowMaps = b.read(frame.shadowMaps, Access::SampledFragment);
            for (uint32_t i : draws) {
                readMesh(b, frame.scene.draws[i]);
                out.draws.push_back(frame.scene.draws[i]);
            }
        },
        [&scene, pipelines, shadowSampler = frame.shadowSampler,
         indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            VkDescriptorBufferInfo frameInfo{res.buffer(d.frame), 0, sizeof(FrameUniforms)};
            VkDescriptorImageInfo shadowInfo{shadowSampler, res.view(d.shadowMaps),
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet writes[] = {bufferWrite(0, &frameInfo),
                                             imageWrite(kShadowMapsBinding, &shadowInfo)};
            for (size_t k = 0; k < indices.size(); ++k) {
                const GpuDraw& draw = scene.draws()[indices[k]];
                pipelines[k]->bind(cmd);
                pipelines[k]->push(cmd, writes);
                pipelines[k]->pushConstants(cmd, draw.constants);
                drawMesh(cmd, res, d.draws[k], draw);
            }
        });
    frame.hdr = data.color;
    frame.depth = data.depth;
}

} // namespace texel
