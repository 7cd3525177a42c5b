#include "passes/procedural/procedural_height.h"

#include "engine/core/error.h"
#include "engine/render/frame_data.h"
#include "engine/scene/solid_texture.h"
#include "passes/height/height_field.h"
#include "passes/height/height_image_pass.h"
#include "passes/procedural/spectral_field.h"
#include "shaders/procedural/bake_height.comp.h"

#include <cstdio>
#include <cstring>
#include <memory>

namespace texel {
namespace {

// The bake's push constants: the tile's texel count.
struct BakeSize {
    glm::ivec2 size;
};

} // namespace

std::string bakedHeightKey(const Material& m) {
    if (solidTextureOf(m.texture) == SolidTexture::Spectral) {
        const SpectralField f = spectralFieldOf(m);
        char key[96];
        std::snprintf(key, sizeof key, "spectral height %u %.9g %u", f.size, f.beta, f.seed);
        return key;
    }
    // Every number solid_textures.glsl reads: the solid part of MappingUniforms.
    const MappingUniforms u = makeMappingUniforms(m);
    std::string key = "solid height " + m.texture;
    auto add = [&key](const float* f, size_t n) {
        for (size_t i = 0; i < n; ++i) {
            char number[32];
            std::snprintf(number, sizeof number, " %.9g", f[i]);
            key += number;
        }
    };
    add(&u.solidFrame[0].x, 12);
    key += " " + std::to_string(u.solidInts.x) + " " + std::to_string(u.solidInts.y) + " " +
           std::to_string(u.solidInts.z);
    add(&u.solidNoise.x, 12);
    add(&u.sinesWave[0].x, size_t(4 * u.solidInts.z));
    add(&u.sinesAmplitude[0].x, size_t(u.solidInts.z));
    return key;
}

ProceduralHeightBaker::ProceduralHeightBaker(Context& ctx, Allocator& allocator, MipGenerator& mips,
                                             SpectralFieldSynth& spectral)
    : ctx_(ctx), allocator_(allocator), mips_(mips), spectral_(spectral) {}

const Pipeline& ProceduralHeightBaker::pipeline(int kind) {
    auto it = pipelines_.find(kind);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    d.name = "bake procedural height " + std::to_string(kind);
    d.shader = {spirvOf(spv_procedural_bake_height_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    // Binding 2 is the Mapping uniform's binding in material.glsl.
    d.bindings = {{1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantBytes = sizeof(BakeSize);
    d.specialization.set(0, int32_t(kind));
    return pipelines_.emplace(kind, createComputePipeline(ctx_, d)).first->second;
}

std::optional<DerivedImage> ProceduralHeightBaker::plan(const Material& m, const Image*) const {
    if (!isBakedHeight(m)) return std::nullopt;
    if (solidTextureOf(m.texture) == SolidTexture::Spectral) {
        const uint32_t n = spectralFieldOf(m).size;
        const uint32_t limit = ctx_.features().maxImageDimension2D;
        if (n > limit)
            throw InputError("'material.spectral_size' " + std::to_string(n) +
                             " is over the device's largest 2D image side, " +
                             std::to_string(limit));
        return heightDerivedImage("height", bakedHeightKey(m),
                                  "spectral height " + std::to_string(n) + "^2",
                                  VK_FORMAT_R16G16B16A16_SFLOAT, n, n, mips_);
    }
    return heightDerivedImage("height", bakedHeightKey(m), "baked " + m.texture + " height",
                              VK_FORMAT_R32G32B32A32_SFLOAT, kProceduralHeightSize,
                              kProceduralHeightSize, mips_);
}

ImageHandle ProceduralHeightBaker::record(RenderGraph& graph, const Material& m, ImageHandle,
                                          ImageHandle target, const ImageDesc& desc) {
    const std::string name = graph.name(target);
    if (solidTextureOf(m.texture) == SolidTexture::Spectral) {
        const ImageHandle level0 = spectral_.record(graph, spectralFieldOf(m), target);
        return mips_.record(graph, level0, desc, MipFilter::Box, name);
    }
    // The material's Mapping uniform (sines' terms do not fit push constants), host-visible and
    // written now: the upload graph runs before this object goes.
    const MappingUniforms u = makeMappingUniforms(m);
    Buffer& uniform =
        uniforms_.emplace_back(allocator_, sizeof u, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               MemoryUsage::Upload, name + " mapping");
    uniform.write(&u, sizeof u);
    const BufferHandle mapping = graph.importBuffer(uniform.name(), uniform.handle(), sizeof u);
    const Pipeline* p = &pipeline(int(solidTextureOf(m.texture)));
    const BakeSize size{{int32_t(desc.width), int32_t(desc.height)}};
    struct Data {
        BufferHandle mapping;
        ImageHandle target;
    };
    const ImageHandle level0 =
        graph
            .addPass<Data>(
                "bake " + name, PassKind::Compute,
                [&](PassBuilder& b, Data& d) {
                    d.mapping = b.read(mapping, Access::UniformCompute);
                    d.target = b.storageWrite(target, Subresource::mip(0));
                },
                [p, size](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
                    const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.mipView(d.target, 0),
                                                    VK_IMAGE_LAYOUT_GENERAL};
                    const VkDescriptorBufferInfo uniform{r.buffer(d.mapping), 0, VK_WHOLE_SIZE};
                    const VkWriteDescriptorSet writes[] = {
                        imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
                        bufferWrite(2, &uniform, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)};
                    p->bind(cmd);
                    p->push(cmd, writes);
                    p->pushConstants(cmd, size);
                    vkCmdDispatch(cmd, (uint32_t(size.size.x) + 7) / 8,
                                  (uint32_t(size.size.y) + 7) / 8, 1);
                })
            .target;
    return mips_.record(graph, level0, desc, MipFilter::Box, name);
}

DerivedImageRecorder ProceduralHeightBaker::recorder() {
    return derivedImageRecorder(*this);
}

DerivedImageRecorder proceduralHeightRecorder(Context& ctx, Allocator& allocator,
                                              MipGenerator& mips, SpectralFieldSynth& spectral) {
    auto baker = std::make_shared<ProceduralHeightBaker>(ctx, allocator, mips, spectral);
    DerivedImageRecorder r;
    r.plan = [baker](const Material& m, const Image* height) { return baker->plan(m, height); };
    r.record = [baker](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                       const ImageDesc& desc) { return baker->record(g, m, height, target, desc); };
    return r;
}

} // namespace texel
