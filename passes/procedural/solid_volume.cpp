#include "passes/procedural/solid_volume.h"

#include "engine/core/error.h"
#include "engine/render/frame_data.h"
#include "engine/scene/solid_texture.h"
#include "passes/height/height_image_pass.h"
#include "passes/procedural/spectral_field.h"
#include "shaders/procedural/bake_solid_r16f.comp.h"
#include "shaders/procedural/bake_solid_r8.comp.h"
#include "shaders/procedural/bake_solid_rgba16f.comp.h"
#include "shaders/procedural/bake_solid_rgba8.comp.h"
#include "shaders/procedural/downsample_volume_r16f.comp.h"
#include "shaders/procedural/downsample_volume_r8.comp.h"
#include "shaders/procedural/downsample_volume_rgba16f.comp.h"
#include "shaders/procedural/downsample_volume_rgba8.comp.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace texel {
namespace {

// Every number a solid texture's bake reads, as text: the key under which materials baking the
// same function at the same size share one volume. The solid part of MappingUniforms, from the
// frame to wood's colours, then the sines terms (solidInts.z of them: none for other textures).
std::string bakeNumbers(const MappingUniforms& u) {
    static_assert(offsetof(MappingUniforms, solidWoodDark) ==
                  offsetof(MappingUniforms, solidFrame) + 9 * sizeof(glm::vec4));
    const float* f = &u.solidFrame[0].x;
    std::string key;
    for (size_t i = 0; i < 10 * 4; ++i) {
        char number[32];
        // The ints of solidInts as ints (their bits are not floats).
        if (i >= 12 && i < 16)
            std::snprintf(number, sizeof number, " %d", u.solidInts[int(i - 12)]);
        else
            std::snprintf(number, sizeof number, " %.9g", f[i]);
        key += number;
    }
    for (int i = 0; i < u.solidInts.z; ++i) {
        char term[96];
        const glm::vec4& w = u.sinesWave[i];
        std::snprintf(term, sizeof term, " sine %.9g %.9g %.9g %.9g %.9g", w.x, w.y, w.z, w.w,
                      u.sinesAmplitude[i / 4][i % 4]);
        key += term;
    }
    return key;
}

// The bake's and the chain's shaders for a volume format (shaders/CMakeLists.txt: VOLUME_FORMAT).
struct VolumeShaders {
    std::span<const uint32_t> bake, downsample;
};

VolumeShaders volumeShaders(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R16_SFLOAT:
        return {spirvOf(spv_procedural_bake_solid_r16f_comp),
                spirvOf(spv_procedural_downsample_volume_r16f_comp)};
    case VK_FORMAT_R8_UNORM:
        return {spirvOf(spv_procedural_bake_solid_r8_comp),
                spirvOf(spv_procedural_downsample_volume_r8_comp)};
    case VK_FORMAT_R8G8B8A8_UNORM:
        return {spirvOf(spv_procedural_bake_solid_rgba8_comp),
                spirvOf(spv_procedural_downsample_volume_rgba8_comp)};
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return {spirvOf(spv_procedural_bake_solid_rgba16f_comp),
                spirvOf(spv_procedural_downsample_volume_rgba16f_comp)};
    default:
        throw Error("SolidVolumeBaker: no shaders for volume format " + std::to_string(format));
    }
}

} // namespace

VkFormat solidVolumeFormat(const Material& m) {
    const bool byte = m.params.choice("solid_precision") == "byte";
    if (isGreySolid(m)) return byte ? VK_FORMAT_R8_UNORM : VK_FORMAT_R16_SFLOAT;
    return byte ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R16G16B16A16_SFLOAT;
}

SolidVolumeBaker::SolidVolumeBaker(Context& ctx, Allocator& allocator, SpectralFieldSynth* spectral)
    : ctx_(ctx), allocator_(allocator), spectral_(spectral) {
    VkPhysicalDeviceFeatures features;
    vkGetPhysicalDeviceFeatures(ctx.physicalDevice(), &features);
    extendedFormats_ = features.shaderStorageImageExtendedFormats;
}

const Pipeline& SolidVolumeBaker::pipeline(int kind, VkFormat format) {
    auto it = pipelines_.find({kind, format});
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    d.name = "bake solid texture " + std::to_string(kind);
    d.shader = {volumeShaders(format).bake, VK_SHADER_STAGE_COMPUTE_BIT};
    // Binding 2 is the Mapping uniform's binding in material.glsl.
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.specialization.set(0, int32_t(kind));
    return pipelines_.emplace(std::pair(kind, format), createComputePipeline(ctx_, d))
        .first->second;
}

const Pipeline& SolidVolumeBaker::downsamplePipeline(VkFormat format) {
    auto it = downsample_.find(format);
    if (it != downsample_.end()) return it->second;
    ComputePipelineDesc d;
    d.name = "solid volume mip";
    d.shader = {volumeShaders(format).downsample, VK_SHADER_STAGE_COMPUTE_BIT};
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    return downsample_.emplace(format, createComputePipeline(ctx_, d)).first->second;
}

uint32_t solidVolumeLevels(uint32_t n) {
    uint32_t levels = 1;
    while (n > 1)
        n /= 2, ++levels;
    return levels;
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
    const VkFormat format = solidVolumeFormat(m);
    if ((format == VK_FORMAT_R16_SFLOAT || format == VK_FORMAT_R8_UNORM) && !extendedFormats_)
        throw Error("baking texture '" + m.texture +
                    "' needs one-channel storage images "
                    "(shaderStorageImageExtendedFormats), which this device does not have");
    const bool mips = m.params.flag("solid_mips");
    std::string key = "solid " + m.texture + " " + std::to_string(n) + " format " +
                      std::to_string(format) + (mips ? " mips" : " level 0");
    if (solidTextureOf(m.texture) == SolidTexture::Spectral3d) {
        // The FFT reads its size, beta and seed only (the frame does not move it: the volume
        // spans the bake's cube).
        const SpectralField f = spectralFieldOf(m);
        char numbers[64];
        std::snprintf(numbers, sizeof numbers, " %.9g %u %.9g", f.beta, f.seed,
                      m.params.number("solid_bake_extent"));
        key += numbers;
    } else {
        key += bakeNumbers(makeMappingUniforms(m));
    }
    DerivedImage d;
    d.param = kSolidVolumeImage;
    d.key = key;
    d.name = "baked " + m.texture + " " + std::to_string(n) + "^3";
    d.desc.kind = ImageKind::Image3D;
    d.desc.format = format;
    d.desc.width = d.desc.height = d.desc.depth = n;
    d.desc.mipLevels = mips ? solidVolumeLevels(n) : 1;
    d.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    return d;
}

ImageHandle SolidVolumeBaker::record(RenderGraph& graph, const Material& m, ImageHandle,
                                     ImageHandle target, const ImageDesc& desc) {
    const uint32_t n = desc.width;
    ImageHandle volume;
    if (solidTextureOf(m.texture) == SolidTexture::Spectral3d) {
        if (!spectral_) throw Error("SolidVolumeBaker: texture 'spectral3d' needs the FFT");
        volume = spectral_->record(graph, spectralFieldOf(m), target);
    } else {
        const Pipeline* p = &pipeline(int(solidTextureOf(m.texture)), desc.format);
        // The material's Mapping uniform, host-visible and written now: the upload graph runs
        // before this object goes.
        const MappingUniforms u = makeMappingUniforms(m);
        Buffer& uniform =
            uniforms_.emplace_back(allocator_, sizeof u, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                   MemoryUsage::Upload, graph.name(target) + " mapping");
        uniform.write(&u, sizeof u);
        const BufferHandle mapping = graph.importBuffer(uniform.name(), uniform.handle(), sizeof u);
        struct Data {
            BufferHandle mapping;
            ImageHandle target;
        };
        volume =
            graph
                .addPass<Data>(
                    "bake " + graph.name(target), PassKind::Compute,
                    [&](PassBuilder& b, Data& d) {
                        d.mapping = b.read(mapping, Access::UniformCompute);
                        d.target = b.storageWrite(target, Subresource::mip(0));
                    },
                    [p, n](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
                        const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.mipView(d.target, 0),
                                                        VK_IMAGE_LAYOUT_GENERAL};
                        const VkDescriptorBufferInfo uniform{r.buffer(d.mapping), 0, VK_WHOLE_SIZE};
                        const VkWriteDescriptorSet writes[] = {
                            imageWrite(0, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
                            bufferWrite(2, &uniform, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)};
                        p->bind(cmd);
                        p->push(cmd, writes);
                        const uint32_t groups = (n + 3) / 4;
                        vkCmdDispatch(cmd, groups, groups, groups);
                    })
                .target;
    }
    // The 3D mip chain: one box-filter dispatch per level, level l - 1 read, level l written.
    const Pipeline* down = desc.mipLevels > 1 ? &downsamplePipeline(desc.format) : nullptr;
    for (uint32_t level = 1; level < desc.mipLevels; ++level) {
        struct Level {
            ImageHandle source, target;
        };
        const uint32_t side = std::max(1u, n >> level);
        volume =
            graph
                .addPass<Level>(
                    "mip " + std::to_string(level) + " of " + graph.name(target), PassKind::Compute,
                    [&](PassBuilder& b, Level& d) {
                        d.source = b.storageRead(volume, Subresource::mip(level - 1));
                        d.target = b.storageWrite(volume, Subresource::mip(level));
                    },
                    [down, side, level](const PassResources& r, const Level& d,
                                        VkCommandBuffer cmd) {
                        const VkDescriptorImageInfo in{VK_NULL_HANDLE,
                                                       r.mipView(d.source, level - 1),
                                                       VK_IMAGE_LAYOUT_GENERAL};
                        const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.mipView(d.target, level),
                                                        VK_IMAGE_LAYOUT_GENERAL};
                        const VkWriteDescriptorSet writes[] = {
                            imageWrite(0, &in, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
                            imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                        down->bind(cmd);
                        down->push(cmd, writes);
                        const uint32_t groups = (side + 3) / 4;
                        vkCmdDispatch(cmd, groups, groups, groups);
                    })
                .target;
    }
    return volume;
}

DerivedImageRecorder SolidVolumeBaker::recorder() {
    return derivedImageRecorder(*this);
}

} // namespace texel
