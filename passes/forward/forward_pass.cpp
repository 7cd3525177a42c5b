#include "passes/forward/forward_pass.h"

#include "engine/core/error.h"
#include "engine/mesh/mesh.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"
#include "shaders/forward/mesh_reference.frag.h"
#include "shaders/forward/mesh_sat.frag.h"

#include <cstddef>
#include <map>

namespace texel {

ForwardPass::ForwardPass(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), samplers_(samplers),
      maxAnisotropy_(ctx.features().samplerAnisotropy ? 16.0f : 1.0f) {
    pipelineFor(FilterVariant::Samplers); // the common one up front; the others on first use
}

int ForwardPass::variantOf(const Material& m) {
    const TextureFilter f = textureFilterOf(m.filter);
    return f == TextureFilter::Sat         ? FilterVariant::Sat
           : f == TextureFilter::Reference ? FilterVariant::Reference
                                           : FilterVariant::Samplers;
}

const Pipeline& ForwardPass::pipelineFor(int variant) const {
    if (pipelines_[variant]) return *pipelines_[variant];
    const std::span<const uint32_t> fragments[3] = {spirvOf(spv_forward_mesh_frag),
                                                    spirvOf(spv_forward_mesh_sat_frag),
                                                    spirvOf(spv_forward_mesh_reference_frag)};
    const char* names[3] = {"forward", "forward sat", "forward reference"};
    GraphicsPipelineDesc desc;
    desc.name = names[variant];
    desc.shaders = {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {fragments[variant], VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                     {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                     {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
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
    pipelines_[variant] = std::make_unique<Pipeline>(createGraphicsPipeline(ctx_, desc));
    return *pipelines_[variant];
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
    } else if (m.filter == "reference") {
        // texelFetch of level 0 only; the sampler's state is not used.
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter != "trilinear" && m.filter != "sat") {
        throw InputError("material.filter '" + m.filter +
                         "' is not supported by the forward technique "
                         "(nearest, bilinear, trilinear, anisotropic, sat, reference)");
    }
    return samplers_.get(s);
}

SatGenerator::Result ForwardPass::recordSat(RenderGraph& graph, ImageHandle texture,
                                            const Image& image, const GpuSat& sat) const {
    if (!satGenerator_) satGenerator_ = std::make_unique<SatGenerator>(ctx_);
    const std::string name = image.name();
    // The texture's level 0 decoded to linear floats by a same-size NEAREST blit (vkCmdBlitImage
    // converts sRGB to linear on read): the SAT must sum linear values, not sRGB bytes.
    auto canBlit = [&](VkFormat f, VkFormatFeatureFlags feature) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(ctx_.physicalDevice(), f, &props);
        return (props.optimalTilingFeatures & feature) != 0;
    };
    if (!canBlit(image.desc().format, VK_FORMAT_FEATURE_BLIT_SRC_BIT) ||
        !canBlit(VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_FEATURE_BLIT_DST_BIT))
        throw InputError("material.filter 'sat': this device cannot blit texture '" + name +
                         "' into RGBA32F (needed to build its table from linear values)");
    ImageDesc linearDesc{ImageKind::Image2D, VK_FORMAT_R32G32B32A32_SFLOAT, image.desc().width,
                         image.desc().height};
    linearDesc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    ImageHandle linear = graph.createImage(name + " linear", linearDesc);
    struct Blit {
        ImageHandle src, dst;
    };
    const VkExtent2D size{image.desc().width, image.desc().height};
    linear = graph
                 .addPass<Blit>(
                     "sat linearize " + name, PassKind::Transfer,
                     [&](PassBuilder& b, Blit& d) {
                         d.src = b.transferSrc(texture, Subresource::mip(0));
                         d.dst = b.transferDst(linear);
                     },
                     [size](const PassResources& res, const Blit& d, VkCommandBuffer cmd) {
                         VkImageBlit2 region{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
                         region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                         region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                         region.srcOffsets[1] =
                             region.dstOffsets[1] = {int32_t(size.width), int32_t(size.height), 1};
                         VkBlitImageInfo2 info{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
                         info.srcImage = res.image(d.src);
                         info.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
                         info.dstImage = res.image(d.dst);
                         info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
                         info.regionCount = 1;
                         info.pRegions = &region;
                         info.filter = VK_FILTER_NEAREST;
                         vkCmdBlitImage2(cmd, &info);
                     })
                 .dst;
    BufferHandle table = graph.importBuffer(sat.table.name(), sat.table.handle(), sat.table.size());
    BufferHandle mean = graph.importBuffer(sat.mean.name(), sat.mean.handle(), sat.mean.size());
    return satGenerator_->record(graph, linear, graph.imageDesc(linear), table, mean, name);
}

ImageHandle ForwardPass::record(RenderGraph& graph, const GpuScene& scene, BufferHandle frame,
                                VkExtent2D extent) const {
    struct Data {
        ImageHandle color, depth;
        BufferHandle frame;
        std::vector<BufferHandle> vertices, indices, mappings, satTables, satMeans;
        std::vector<ImageHandle> textures;
    };
    ImageDesc colorDesc{ImageKind::Image2D, kHdrFormat, extent.width, extent.height};
    ImageDesc depthDesc{ImageKind::Image2D, kDepthFormat, extent.width, extent.height};
    ImageHandle color = graph.createImage("hdr color", colorDesc);
    ImageHandle depth = graph.createImage("depth", depthDesc);
    const glm::vec3 bg = scene.scene().output.background;

    // The draws' buffers and textures are imported so the graph knows the pass reads them;
    // each image once, as the SAT passes of a first frame also read it.
    std::vector<BufferHandle> vertices, indices, mappings, satTables, satMeans;
    std::vector<ImageHandle> textures;
    std::map<const Image*, ImageHandle> importedTextures;
    std::map<const GpuSat*, SatGenerator::Result> sats;
    for (const GpuDraw& d : scene.draws()) {
        if (!importedTextures.count(d.texture))
            importedTextures[d.texture] =
                graph.importImage(d.texture->name(), external(*d.texture),
                                  ImageState::after(Access::SampledFragment));
        const ImageHandle texture = importedTextures.at(d.texture);
        if (!sats.count(d.sat)) {
            if (generated_.count(d.sat) || d.sat == scene.noSat()) {
                const BufferState ready = BufferState::after(Access::StorageBufferReadGraphics);
                sats[d.sat] = {graph.importBuffer(d.sat->table.name(), d.sat->table.handle(),
                                                  d.sat->table.size(), ready),
                               graph.importBuffer(d.sat->mean.name(), d.sat->mean.handle(),
                                                  d.sat->mean.size(), ready)};
            } else {
                sats[d.sat] = recordSat(graph, texture, *d.texture, *d.sat);
                generated_.insert(d.sat);
            }
        }
        satTables.push_back(sats.at(d.sat).table);
        satMeans.push_back(sats.at(d.sat).mean);
        textures.push_back(texture);
        mappings.push_back(graph.importBuffer(d.mapping->name(), d.mapping->handle(),
                                              d.mapping->size(),
                                              BufferState::after(Access::UniformGraphics)));
        vertices.push_back(graph.importBuffer(d.mesh->vertices.name(), d.mesh->vertices.handle(),
                                              d.mesh->vertices.size(),
                                              BufferState::after(Access::VertexBuffer)));
        indices.push_back(graph.importBuffer(d.mesh->indices.name(), d.mesh->indices.handle(),
                                             d.mesh->indices.size(),
                                             BufferState::after(Access::IndexBuffer)));
    }

    std::vector<VkSampler> samplers;
    std::vector<const Pipeline*> pipelines;
    for (const GpuDraw& d : scene.draws()) {
        samplers.push_back(samplerFor(d.instance->material));
        pipelines.push_back(&pipelineFor(variantOf(d.instance->material)));
    }

    const Data& data = graph.addPass<Data>(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.color =
                b.colorAttachment(color, AttachmentLoad::clearColor(bg.r, bg.g, bg.b, 1.0f));
            out.depth = b.depthAttachment(depth, 1.0f);
            out.frame = b.read(frame, Access::UniformGraphics);
            for (size_t i = 0; i < vertices.size(); ++i) {
                out.vertices.push_back(b.read(vertices[i], Access::VertexBuffer));
                out.indices.push_back(b.read(indices[i], Access::IndexBuffer));
                out.textures.push_back(b.read(textures[i], Access::SampledFragment));
                out.mappings.push_back(b.read(mappings[i], Access::UniformGraphics));
                out.satTables.push_back(b.read(satTables[i], Access::StorageBufferReadGraphics));
                out.satMeans.push_back(b.read(satMeans[i], Access::StorageBufferReadGraphics));
            }
        },
        [&scene, samplers, pipelines](const PassResources& res, const Data& d,
                                      VkCommandBuffer cmd) {
            VkDescriptorBufferInfo frameInfo{res.buffer(d.frame), 0, sizeof(FrameUniforms)};
            for (size_t i = 0; i < scene.draws().size(); ++i) {
                const GpuDraw& draw = scene.draws()[i];
                VkDescriptorImageInfo tex{samplers[i], res.view(d.textures[i]),
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorBufferInfo mappingInfo{res.buffer(d.mappings[i]), 0,
                                                   sizeof(MappingUniforms)};
                VkDescriptorBufferInfo satInfo{res.buffer(d.satTables[i]), 0, VK_WHOLE_SIZE};
                VkDescriptorBufferInfo meanInfo{res.buffer(d.satMeans[i]), 0, 16};
                VkWriteDescriptorSet writes[] = {
                    bufferWrite(0, &frameInfo), imageWrite(1, &tex), bufferWrite(2, &mappingInfo),
                    bufferWrite(3, &satInfo, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    bufferWrite(4, &meanInfo, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)};
                const Pipeline& pipeline = *pipelines[i];
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, draw.constants);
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
