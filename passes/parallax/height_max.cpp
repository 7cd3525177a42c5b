#include "passes/parallax/height_max.h"

#include "engine/core/error.h"
#include "passes/height/height_field.h"
#include "shaders/parallax/height_max_function.comp.h"
#include "shaders/parallax/height_max_image.comp.h"

#include <glm/glm.hpp>

namespace texel {
namespace {

struct MaxParams {
    glm::ivec2 size;
    uint32_t depthMap;
};

} // namespace

bool wantsHeightMax(const Material& m) {
    return m.technique == "relief" && m.params.choice("relief_accel") == "quadtree";
}

std::optional<DerivedImage> HeightMaxChain::plan(const Material& material,
                                                 const Image* height) const {
    if (!wantsHeightMax(material)) return std::nullopt;
    const bool depth = height && material.params.choice("parallax_map") == "depth";
    DerivedImage d;
    d.param = "height_max";
    // The full path of an image (its file name alone could repeat), the name of a function.
    d.key = "height max of " +
            (height ? material.params.choice("height") : heightFieldName(material)) +
            (depth ? " (depth map)" : "");
    d.name = "height max of " + heightFieldName(material);
    d.desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    d.desc.width = height ? height->desc().width : kFunctionMaxSize;
    d.desc.height = height ? height->desc().height : kFunctionMaxSize;
    d.desc.mipLevels = 0; // full chain, down to the tile's 1x1
    d.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                   VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    MipGenerator::prepareImage(d.desc);
    mips_.requireSupported(d.desc, d.key);
    return d;
}

const Pipeline& HeightMaxChain::pipeline(int heightKind) {
    auto it = pipelines_.find(heightKind);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    const bool image = heightKind == 0; // TEXEL_HEIGHT_IMAGE
    d.name = image ? "height max from image" : "height max from function";
    d.shader = {image ? spirvOf(spv_parallax_height_max_image_comp)
                      : spirvOf(spv_parallax_height_max_function_comp),
                VK_SHADER_STAGE_COMPUTE_BIT};
    if (image)
        d.bindings.push_back(
            {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT});
    d.bindings.push_back({1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantBytes = sizeof(MaxParams);
    if (!image) d.specialization.set(0, int32_t(heightKind));
    return pipelines_.emplace(heightKind, createComputePipeline(ctx_, d)).first->second;
}

ImageHandle HeightMaxChain::record(RenderGraph& graph, const Material& material, ImageHandle height,
                                   ImageHandle target, const ImageDesc& desc) {
    const int kind = heightFieldKind(material);
    if ((kind == 0) != height.valid())
        throw Error("height max chain: the height image and the material disagree");
    const Pipeline* p = &pipeline(kind);
    const MaxParams params{
        {int32_t(desc.width), int32_t(desc.height)},
        uint32_t(height.valid() && material.params.choice("parallax_map") == "depth")};
    struct Data {
        ImageHandle height, target;
    };
    const std::string name = graph.name(target);
    ImageHandle level0 =
        graph
            .addPass<Data>(
                "max level 0 " + name, PassKind::Compute,
                [&](PassBuilder& b, Data& d) {
                    if (height.valid()) d.height = b.sample(height, VK_SHADER_STAGE_COMPUTE_BIT);
                    d.target = b.storageWrite(target, Subresource::mip(0));
                },
                [p, params, sampler = sampler_](const PassResources& res, const Data& d,
                                                VkCommandBuffer cmd) {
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
                    p->pushConstants(cmd, params);
                    vkCmdDispatch(cmd, (uint32_t(params.size.x) + 7) / 8,
                                  (uint32_t(params.size.y) + 7) / 8, 1);
                })
            .target;
    return mips_.record(graph, level0, desc, MipFilter::Max, name);
}

DerivedImageRecorder HeightMaxChain::recorder() {
    DerivedImageRecorder r;
    r.plan = [this](const Material& m, const Image* height) { return plan(m, height); };
    r.record = [this](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                      const ImageDesc& desc) { return record(g, m, height, target, desc); };
    return r;
}

} // namespace texel
