#include "passes/normal/normal_map_generator.h"

#include "engine/core/error.h"
#include "passes/height/height_field.h"
#include "shaders/normal/derive_function.comp.h"
#include "shaders/normal/derive_image.comp.h"

#include <cmath>
#include <cstdio>

namespace texel {
namespace {

struct DeriveParams {
    glm::ivec2 size;
    glm::vec2 strength;
};

// GpuScene asks about every material; only the normal technique declares normal_map.
bool wantsDerived(const Material& m) {
    return m.technique == "normal" && !m.params.isImage("normal_map") &&
           m.params.choice("normal_map") == "derived";
}

} // namespace

glm::vec2 derivedNormalStrength(const Material& m) {
    return float(m.params.number("height_scale")) * glm::abs(m.uvScale) / 2.0f;
}

std::optional<DerivedImage> NormalMapGenerator::plan(const Material& material,
                                                     const Image* height) const {
    if (!wantsDerived(material)) return std::nullopt;
    const glm::vec2 a = derivedNormalStrength(material);
    char strength[64];
    std::snprintf(strength, sizeof strength, "%.9g %.9g", a.x, a.y);
    DerivedImage d;
    d.param = "normal_map";
    // The full path of an image (its file name alone could repeat), the name of a function.
    d.key = "normal from " +
            (height ? material.params.choice("height") : heightFieldName(material)) + " strength " +
            strength;
    d.name = "normal from " + heightFieldName(material);
    d.desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    d.desc.width = height ? height->desc().width : kFunctionNormalMapSize;
    d.desc.height = height ? height->desc().height : kFunctionNormalMapSize;
    d.desc.mipLevels = 0; // full chain
    d.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                   VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    MipGenerator::prepareImage(d.desc);
    mips_.requireSupported(d.desc, d.key);
    return d;
}

const Pipeline& NormalMapGenerator::pipeline(int heightKind) {
    auto it = pipelines_.find(heightKind);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    const bool image = heightKind == 0; // TEXEL_HEIGHT_IMAGE
    d.name = image ? "normal map from height image" : "normal map from height function";
    d.shader = {image ? spirvOf(spv_normal_derive_image_comp)
                      : spirvOf(spv_normal_derive_function_comp),
                VK_SHADER_STAGE_COMPUTE_BIT};
    if (image)
        d.bindings.push_back(
            {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT});
    d.bindings.push_back({1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantBytes = sizeof(DeriveParams);
    if (!image) d.specialization.set(0, int32_t(heightKind));
    return pipelines_.emplace(heightKind, createComputePipeline(ctx_, d)).first->second;
}

ImageHandle NormalMapGenerator::record(RenderGraph& graph, const Material& material,
                                       ImageHandle height, ImageHandle target,
                                       const ImageDesc& desc) {
    const int kind = heightFieldKind(material);
    if ((kind == 0) != height.valid())
        throw Error("normal map generator: the height image and the material disagree");
    const Pipeline* p = &pipeline(kind);
    const DeriveParams params{{int32_t(desc.width), int32_t(desc.height)},
                              derivedNormalStrength(material)};
    struct Data {
        ImageHandle height, target;
    };
    const std::string name = graph.name(target);
    ImageHandle level0 =
        graph
            .addPass<Data>(
                "derive " + name, PassKind::Compute,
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
    // Averaged normals: each level's are shorter than 1; the shader renormalizes.
    return mips_.record(graph, level0, desc, MipFilter::Box, name);
}

DerivedImageRecorder NormalMapGenerator::recorder() {
    DerivedImageRecorder r;
    r.plan = [this](const Material& m, const Image* height) { return plan(m, height); };
    r.record = [this](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                      const ImageDesc& desc) { return record(g, m, height, target, desc); };
    return r;
}

} // namespace texel
