#include "passes/height/height_image_pass.h"

#include "engine/core/error.h"
#include "passes/height/height_field.h"

#include <vector>

namespace texel {

DerivedImage heightDerivedImage(std::string param, std::string key, std::string name,
                                VkFormat format, uint32_t width, uint32_t height,
                                const MipGenerator& mips) {
    DerivedImage d;
    d.param = std::move(param);
    d.key = std::move(key);
    d.name = std::move(name);
    d.desc.format = format;
    d.desc.width = width;
    d.desc.height = height;
    d.desc.mipLevels = 0; // the full chain
    d.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                   VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    MipGenerator::prepareImage(d.desc);
    mips.requireSupported(d.desc, d.key);
    return d;
}

const Pipeline& HeightImagePass::pipeline(int heightKind) {
    auto it = pipelines_.find(heightKind);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    const bool image = heightKind == 0; // TEXEL_HEIGHT_IMAGE
    d.name = shaders_.name + (image ? " from height image" : " from height function");
    d.shader = {image ? shaders_.fromImage : shaders_.fromFunction, VK_SHADER_STAGE_COMPUTE_BIT};
    if (image)
        d.bindings.push_back(
            {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT});
    d.bindings.push_back({1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantBytes = shaders_.pushConstantBytes;
    if (!image) d.specialization.set(0, int32_t(heightKind));
    return pipelines_.emplace(heightKind, createComputePipeline(ctx_, d)).first->second;
}

ImageHandle HeightImagePass::record(RenderGraph& graph, const Material& material,
                                    ImageHandle height, ImageHandle target, const ImageDesc& desc,
                                    std::span<const std::byte> constants) {
    const int kind = heightFieldKind(material);
    if ((kind == 0) != height.valid())
        throw Error(shaders_.name + ": the height image and the material disagree");
    if (constants.size() != shaders_.pushConstantBytes)
        throw Error(shaders_.name + ": push constants of the wrong size");
    const Pipeline* p = &pipeline(kind);
    struct Data {
        ImageHandle height, target;
    };
    const std::string name = graph.name(target);
    const uint32_t width = desc.width, rows = desc.height;
    ImageHandle level0 =
        graph
            .addPass<Data>(
                shaders_.name + " level 0 " + name, PassKind::Compute,
                [&](PassBuilder& b, Data& d) {
                    if (height.valid()) d.height = b.sample(height, VK_SHADER_STAGE_COMPUTE_BIT);
                    d.target = b.storageWrite(target, Subresource::mip(0));
                },
                [p, width, rows, sampler = sampler_,
                 bytes = std::vector<std::byte>(constants.begin(), constants.end())](
                    const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                    VkDescriptorImageInfo heightInfo{};
                    VkDescriptorImageInfo out{VK_NULL_HANDLE, res.storageView(d.target, 0),
                                              VK_IMAGE_LAYOUT_GENERAL};
                    std::vector<VkWriteDescriptorSet> writes;
                    if (d.height.valid()) {
                        heightInfo = {sampler, res.view(d.height),
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                        writes.push_back(imageWrite(0, &heightInfo));
                    }
                    writes.push_back(imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE));
                    p->bind(cmd);
                    p->push(cmd, writes);
                    p->pushConstantBytes(cmd, bytes.data(), uint32_t(bytes.size()));
                    vkCmdDispatch(cmd, (width + 7) / 8, (rows + 7) / 8, 1);
                })
            .target;
    return mips_.record(graph, level0, desc, shaders_.chain, name);
}

} // namespace texel
