#include "passes/procedural/solid_volume.h"

#include "engine/core/error.h"
#include "engine/render/frame_data.h"
#include "engine/scene/solid_texture.h"
#include "passes/height/height_image_pass.h"
#include "shaders/procedural/bake_solid.comp.h"

#include <cstdio>
#include <cstring>

namespace texel {
namespace {

// bake_solid.comp.glsl's push constants: MappingUniforms' solid part.
struct BakeParams {
    glm::vec4 solidFrame[3];
    glm::ivec4 solidInts;
    glm::vec4 solidNoise;
    glm::vec4 solidWood;
    glm::vec4 solidMarble;
};
static_assert(sizeof(BakeParams) <= 128);

BakeParams bakeParams(const Material& m) {
    const MappingUniforms u = makeMappingUniforms(m);
    BakeParams p;
    std::memcpy(p.solidFrame, u.solidFrame, sizeof p.solidFrame);
    p.solidInts = u.solidInts;
    p.solidNoise = u.solidNoise;
    p.solidWood = u.solidWood;
    p.solidMarble = u.solidMarble;
    return p;
}

} // namespace

SolidVolumeBaker::SolidVolumeBaker(Context& ctx) : ctx_(ctx) {}

const Pipeline& SolidVolumeBaker::pipeline(int kind) {
    auto it = pipelines_.find(kind);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    d.name = "bake solid texture " + std::to_string(kind);
    d.shader = {spirvOf(spv_procedural_bake_solid_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantBytes = sizeof(BakeParams);
    d.specialization.set(0, int32_t(kind));
    return pipelines_.emplace(kind, createComputePipeline(ctx_, d)).first->second;
}

std::optional<DerivedImage> SolidVolumeBaker::plan(const Material& m, const Image*) const {
    if (!isBakedSolid(m)) return std::nullopt;
    const uint32_t n = uint32_t(m.params.integer("solid_resolution"));
    const uint32_t limit = ctx_.features().maxImageDimension3D;
    if (n > limit)
        throw InputError("'material.solid_resolution' " + std::to_string(n) +
                         " is over the device's largest 3D image side, " + std::to_string(limit));
    // Materials baking the same function at the same size share one volume: the key is every
    // number the bake reads.
    const BakeParams p = bakeParams(m);
    std::string key = "solid " + m.texture + " " + std::to_string(n);
    const float* f = &p.solidFrame[0].x;
    for (size_t i = 0; i < sizeof p / sizeof(float); ++i) {
        char number[32];
        std::snprintf(number, sizeof number, " %.9g", f[i]);
        key += number;
    }
    DerivedImage d;
    d.param = kSolidVolumeImage;
    d.key = key;
    d.name = "baked " + m.texture + " " + std::to_string(n) + "^3";
    d.desc.kind = ImageKind::Image3D;
    d.desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    d.desc.width = d.desc.height = d.desc.depth = n;
    d.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    return d;
}

ImageHandle SolidVolumeBaker::record(RenderGraph& graph, const Material& m, ImageHandle,
                                     ImageHandle target, const ImageDesc& desc) {
    const Pipeline* p = &pipeline(int(solidTextureOf(m.texture)));
    const BakeParams params = bakeParams(m);
    const uint32_t n = desc.width;
    struct Data {
        ImageHandle target;
    };
    return graph
        .addPass<Data>(
            "bake " + graph.name(target), PassKind::Compute,
            [&](PassBuilder& b, Data& d) { d.target = b.storageWrite(target); },
            [p, params, n](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
                const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.view(d.target),
                                                VK_IMAGE_LAYOUT_GENERAL};
                const VkWriteDescriptorSet write =
                    imageWrite(0, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
                p->bind(cmd);
                p->push(cmd, {&write, 1});
                p->pushConstants(cmd, params);
                const uint32_t groups = (n + 3) / 4;
                vkCmdDispatch(cmd, groups, groups, groups);
            })
        .target;
}

DerivedImageRecorder SolidVolumeBaker::recorder() {
    return derivedImageRecorder(*this);
}

} // namespace texel
