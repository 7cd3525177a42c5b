#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "engine/mesh/mesh.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"

#include <cstddef>

namespace texel {

ForwardPass::ForwardPass(Context& ctx, SamplerCache& samplers)
    : samplers_(samplers), maxAnisotropy_(ctx.features().samplerAnisotropy ? 16.0f : 1.0f) {
    GraphicsPipelineDesc desc;
    desc.name = "forward";
    desc.shaders = {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {spirvOf(spv_forward_mesh_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                     {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.pushConstantBytes = sizeof(DrawConstants);
    desc.vertices.stride = sizeof(Vertex);
    desc.vertices.attributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, tangent))},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))}};
    desc.colorFormats = {kHdrFormat};
    desc.depthFormat = kDepthFormat;
    // Open surfaces (a plane, an OBJ with holes) are seen from both sides; the shader flips
    // the normal of back faces.
    desc.cullMode = VK_CULL_MODE_NONE;
    pipeline_ = createGraphicsPipeline(ctx, desc);
}

VkSampler ForwardPass::samplerFor(const Material& m) const {
    SamplerDesc s; // trilinear, repeat
    if (m.filter == "nearest") {
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter == "bilinear") {
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter == "anisotropic") {
        s.maxAnisotropy = maxAnisotropy_;
    } else if (m.filter != "trilinear") {
        throw InputError("material.filter '" + m.filter + "' is not supported by the forward technique "
                         "(nearest, bilinear, trilinear, anisotropic)");
    }
    return samplers_.get(s);
}

ImageHandle ForwardPass::record(RenderGraph& graph, const GpuScene& scene, BufferHandle frame,
                                VkExtent2D extent) const {
    struct Data {
        ImageHandle color, depth;
        BufferHandle frame;
        std::vector<BufferHandle> vertices, indices, mappings;
        std::vector<ImageHandle> textures;
    };
    ImageDesc colorDesc{ImageKind::Image2D, kHdrFormat, extent.width, extent.height};
    ImageDesc depthDesc{ImageKind::Image2D, kDepthFormat, extent.width, extent.height};
    ImageHandle color = graph.createImage("hdr color", colorDesc);
    ImageHandle depth = graph.createImage("depth", depthDesc);
    const glm::vec3 bg = scene.scene().output.background;

    // The draws' buffers and textures are imported so the graph knows the pass reads them.
    std::vector<BufferHandle> vertices, indices, mappings;
    std::vector<ImageHandle> textures;
    for (const GpuDraw& d : scene.draws()) {
        mappings.push_back(graph.importBuffer(d.mapping->name(), d.mapping->handle(), d.mapping->size(),
                                              BufferState::after(Access::UniformGraphics)));
        vertices.push_back(graph.importBuffer(d.mesh->vertices.name(), d.mesh->vertices.handle(),
                                              d.mesh->vertices.size(), BufferState::after(Access::VertexBuffer)));
        indices.push_back(graph.importBuffer(d.mesh->indices.name(), d.mesh->indices.handle(),
                                             d.mesh->indices.size(), BufferState::after(Access::IndexBuffer)));
        textures.push_back(graph.importImage(d.texture->name(), external(*d.texture),
                                             ImageState::after(Access::SampledFragment)));
    }

    std::vector<VkSampler> samplers;
    for (const GpuDraw& d : scene.draws()) samplers.push_back(samplerFor(d.instance->material));

    const Data& data = graph.addPass<Data>(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.color = b.colorAttachment(color, AttachmentLoad::clearColor(bg.r, bg.g, bg.b, 1.0f));
            out.depth = b.depthAttachment(depth, 1.0f);
            out.frame = b.read(frame, Access::UniformGraphics);
            for (size_t i = 0; i < vertices.size(); ++i) {
                out.vertices.push_back(b.read(vertices[i], Access::VertexBuffer));
                out.indices.push_back(b.read(indices[i], Access::IndexBuffer));
                out.textures.push_back(b.read(textures[i], Access::SampledFragment));
                out.mappings.push_back(b.read(mappings[i], Access::UniformGraphics));
            }
        },
        [this, &scene, samplers](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            pipeline_.bind(cmd);
            VkDescriptorBufferInfo frameInfo{res.buffer(d.frame), 0, sizeof(FrameUniforms)};
            for (size_t i = 0; i < scene.draws().size(); ++i) {
                const GpuDraw& draw = scene.draws()[i];
                VkDescriptorImageInfo tex{samplers[i], res.view(d.textures[i]),
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorBufferInfo mappingInfo{res.buffer(d.mappings[i]), 0, sizeof(MappingUniforms)};
                VkWriteDescriptorSet writes[] = {bufferWrite(0, &frameInfo), imageWrite(1, &tex),
                                                 bufferWrite(2, &mappingInfo)};
                pipeline_.push(cmd, writes);
                pipeline_.pushConstants(cmd, draw.constants);
                VkBuffer vb = res.buffer(d.vertices[i]);
                VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
                vkCmdBindIndexBuffer(cmd, res.buffer(d.indices[i]), 0, VK_INDEX_TYPE_UINT32);
                vkCmdDrawIndexed(cmd, draw.mesh->indexCount, 1, 0, 0, 0);
            }
        });
    return data.color;
}

} // namespace texel
