#include "passes/procedural/procedural_height.h"

#include "engine/core/error.h"
#include "engine/render/frame_data.h"
#include "engine/scene/solid_texture.h"
#include "passes/height/height_field.h"
#include "passes/height/height_image_pass.h"
#include "passes/material/surface_material.h"
#include "passes/procedural/spectral_field.h"
#include "shaders/procedural/bake_height_function.comp.h"
#include "shaders/procedural/bake_height_object.vert.h"
#include "shaders/procedural/bake_height_object_function.frag.h"
#include "shaders/procedural/bake_height_object_volume.frag.h"
#include "shaders/procedural/bake_height_volume.comp.h"
#include "shaders/procedural/dilate_height.comp.h"

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <memory>

namespace texel {
namespace {

// The bake's push constants: the tile's texel count.
struct BakeSize {
    glm::ivec2 size;
};
// The dilation's: the image's texel count and the window's reach.
struct DilateParams {
    glm::ivec2 size;
    int32_t radius;
};

// Whether the bake's kind (TEXEL_SOLID_*, SolidTexture) is read from the material's baked volume
// (texture spectral3d: the bake shaders' VOLUME variant) rather than evaluated as a function.
bool isVolumeKind(int kind) {
    return kind == int(SolidTexture::Spectral3d);
}

// Binding 5, the volume (solid_volume.glsl), in the VOLUME variants only.
constexpr uint32_t kVolumeBinding = kSolidTextureBinding;

// Appends binding 5's write for a volume height (`info` must outlive the push); nothing for a
// function.
void addVolumeWrite(std::vector<VkWriteDescriptorSet>& writes, VkDescriptorImageInfo& info,
                    const PassResources& r, ImageHandle volume, VkSampler sampler) {
    if (!volume.valid()) return;
    info = {sampler, r.view(volume), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    writes.push_back(imageWrite(kVolumeBinding, &info));
}

} // namespace

uint32_t bakedHeightSize(const Material& m) {
    if (solidTextureOf(m.texture) == SolidTexture::Spectral) return spectralFieldOf(m).size;
    return uint32_t(m.params.integer("height_resolution"));
}

std::string bakedHeightKey(const Material& m) {
    if (solidTextureOf(m.texture) == SolidTexture::Spectral) {
        const SpectralField f = spectralFieldOf(m);
        char key[96];
        std::snprintf(key, sizeof key, "spectral height %u %.9g %u", f.size, f.beta, f.seed);
        return key;
    }
    if (isVolumeKind(int(solidTextureOf(m.texture)))) {
        // Every number the volume is made from (SolidVolumeBaker's key) and its format.
        const SpectralField f = spectralFieldOf(m);
        char key[160];
        std::snprintf(key, sizeof key, "volume height %s %u of %u^3 %.9g %u %.9g %s",
                      m.params.choice("height_space").c_str(), bakedHeightSize(m), f.size, f.beta,
                      f.seed, m.params.number("solid_bake_extent"),
                      m.params.choice("solid_precision").c_str());
        return key;
    }
    // Every number solid_textures.glsl reads: the solid part of MappingUniforms.
    const MappingUniforms u = makeMappingUniforms(m);
    std::string key = "solid height " + m.texture + " " + m.params.choice("height_space") + " " +
                      std::to_string(bakedHeightSize(m));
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
    // solidNoise, solidWood, solidMarble and solidWoodGrain (the colours are not the height).
    static_assert(offsetof(MappingUniforms, solidWoodGrain) ==
                  offsetof(MappingUniforms, solidNoise) + 3 * sizeof(glm::vec4));
    add(&u.solidNoise.x, 16);
    add(&u.sinesWave[0].x, size_t(4 * u.solidInts.z));
    add(&u.sinesAmplitude[0].x, size_t(u.solidInts.z));
    return key;
}

ProceduralHeightBaker::ProceduralHeightBaker(Context& ctx, Allocator& allocator,
                                             SamplerCache& samplers, MipGenerator& mips,
                                             SpectralFieldSynth& spectral)
    : ctx_(ctx), allocator_(allocator), mips_(mips), spectral_(spectral),
      volumeSampler_(MaterialSamplers(ctx, samplers).solid()) {}

const Pipeline& ProceduralHeightBaker::pipeline(int kind) {
    auto it = pipelines_.find(kind);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    d.name = "bake procedural height " + std::to_string(kind);
    d.shader = {isVolumeKind(kind) ? spirvOf(spv_procedural_bake_height_volume_comp)
                                   : spirvOf(spv_procedural_bake_height_function_comp),
                VK_SHADER_STAGE_COMPUTE_BIT};
    // Binding 2 is the Mapping uniform's binding in material.glsl.
    d.bindings = {{1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    if (isVolumeKind(kind))
        d.bindings.push_back({kVolumeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                              VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantBytes = sizeof(BakeSize);
    d.specialization.set(0, int32_t(kind));
    return pipelines_.emplace(kind, createComputePipeline(ctx_, d)).first->second;
}

const Pipeline& ProceduralHeightBaker::objectPipeline(int kind) {
    auto it = objectPipelines_.find(kind);
    if (it != objectPipelines_.end()) return it->second;
    GraphicsPipelineDesc d;
    d.name = "bake procedural height at the object point " + std::to_string(kind);
    d.shaders = {{spirvOf(spv_procedural_bake_height_object_vert), VK_SHADER_STAGE_VERTEX_BIT},
                 {isVolumeKind(kind) ? spirvOf(spv_procedural_bake_height_object_volume_frag)
                                     : spirvOf(spv_procedural_bake_height_object_function_frag),
                  VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.bindings = {{2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    if (isVolumeKind(kind))
        d.bindings.push_back({kVolumeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                              VK_SHADER_STAGE_FRAGMENT_BIT});
    d.specialization.set(0, int32_t(kind));
    // Position and uv of the mesh's Vertex, the only two the bake reads.
    d.vertices.stride = sizeof(Vertex);
    d.vertices.attributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))}};
    d.cullMode = VK_CULL_MODE_NONE; // a chart may be mirrored in uv
    d.colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT};
    d.depthTest = d.depthWrite = false;
    return objectPipelines_.emplace(kind, createGraphicsPipeline(ctx_, d)).first->second;
}

const Pipeline& ProceduralHeightBaker::dilatePipeline() {
    if (dilate_.handle()) return dilate_;
    ComputePipelineDesc d;
    d.name = "dilate baked height";
    d.shader = {spirvOf(spv_procedural_dilate_height_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantBytes = sizeof(DilateParams);
    dilate_ = createComputePipeline(ctx_, d);
    return dilate_;
}

std::optional<DerivedImage> ProceduralHeightBaker::plan(const Material& m, const Image*,
                                                        const DerivedMesh& mesh) const {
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
    const uint32_t n = bakedHeightSize(m);
    const uint32_t limit = ctx_.features().maxImageDimension2D;
    if (n > limit)
        throw InputError("'material.height_resolution' " + std::to_string(n) +
                         " is over the device's largest 2D image side, " + std::to_string(limit));
    if (!isObjectSpaceHeight(m))
        return heightDerivedImage("height", bakedHeightKey(m), "baked " + m.texture + " height",
                                  VK_FORMAT_R32G32B32A32_SFLOAT, n, n, mips_);
    if (!mesh.mesh || !mesh.mesh->hasUVs)
        throw InputError("material.height_space 'object' bakes the height over the mesh's uv: "
                         "mesh '" +
                         mesh.key + "' has no texture coordinates");
    // One image per mesh: the texel's point depends on the mesh's uv.
    return heightDerivedImage("height", bakedHeightKey(m) + " on " + mesh.key,
                              "baked " + m.texture + " height at the object point",
                              VK_FORMAT_R32G32B32A32_SFLOAT, n, n, mips_);
}

ImageHandle ProceduralHeightBaker::recordObjectSpace(RenderGraph& graph, BufferHandle mapping,
                                                     ImageHandle volume, int kind,
                                                     ImageHandle target, const ImageDesc& desc,
                                                     const DerivedMesh& mesh) {
    const std::string name = graph.name(target);
    ImageDesc rasterDesc;
    rasterDesc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    rasterDesc.width = desc.width;
    rasterDesc.height = desc.height;
    const ImageHandle raster = graph.createImage(name + " over uv", rasterDesc);
    const Pipeline* draw = &objectPipeline(kind);
    const uint32_t indexCount = mesh.mesh->indexCount;
    struct Raster {
        BufferHandle mapping, vertices, indices;
        ImageHandle volume, raster;
    };
    const VkSampler sampler = volumeSampler_;
    const ImageHandle rasterized =
        graph
            .addPass<Raster>(
                "rasterize " + name + " over uv", PassKind::Graphics,
                [&](PassBuilder& b, Raster& d) {
                    d.mapping = b.read(mapping, Access::UniformGraphics);
                    d.vertices = b.read(mesh.vertices, Access::VertexBuffer);
                    d.indices = b.read(mesh.indices, Access::IndexBuffer);
                    if (volume.valid()) d.volume = b.read(volume, Access::SampledFragment);
                    // Alpha 0: no triangle covers the texel.
                    d.raster = b.colorAttachment(raster, AttachmentLoad::clearColor(0, 0, 0, 0));
                },
                [draw, indexCount, sampler](const PassResources& r, const Raster& d,
                                            VkCommandBuffer cmd) {
                    const VkDescriptorBufferInfo uniform{r.buffer(d.mapping), 0, VK_WHOLE_SIZE};
                    std::vector<VkWriteDescriptorSet> writes = {
                        bufferWrite(2, &uniform, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)};
                    VkDescriptorImageInfo field{};
                    addVolumeWrite(writes, field, r, d.volume, sampler);
                    draw->bind(cmd);
                    draw->push(cmd, writes);
                    const VkBuffer vb = r.buffer(d.vertices);
                    const VkDeviceSize offset = 0;
                    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
                    vkCmdBindIndexBuffer(cmd, r.buffer(d.indices), 0, VK_INDEX_TYPE_UINT32);
                    vkCmdDrawIndexed(cmd, indexCount, 1, 0, 0, 0);
                })
            .raster;
    const Pipeline* dilate = &dilatePipeline();
    const DilateParams params{{int32_t(desc.width), int32_t(desc.height)}, kHeightDilation};
    struct Dilate {
        ImageHandle raster, target;
    };
    return graph
        .addPass<Dilate>(
            "dilate " + name, PassKind::Compute,
            [&](PassBuilder& b, Dilate& d) {
                d.raster = b.storageRead(rasterized);
                d.target = b.storageWrite(target, Subresource::mip(0));
            },
            [dilate, params](const PassResources& r, const Dilate& d, VkCommandBuffer cmd) {
                const VkDescriptorImageInfo in{VK_NULL_HANDLE, r.view(d.raster),
                                               VK_IMAGE_LAYOUT_GENERAL};
                const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.mipView(d.target, 0),
                                                VK_IMAGE_LAYOUT_GENERAL};
                const VkWriteDescriptorSet writes[] = {
                    imageWrite(0, &in, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
                    imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                dilate->bind(cmd);
                dilate->push(cmd, writes);
                dilate->pushConstants(cmd, params);
                vkCmdDispatch(cmd, (uint32_t(params.size.x) + 7) / 8,
                              (uint32_t(params.size.y) + 7) / 8, 1);
            })
        .target;
}

ImageHandle ProceduralHeightBaker::record(RenderGraph& graph, const Material& m, ImageHandle,
                                          ImageHandle target, const ImageDesc& desc,
                                          const DerivedMesh& mesh) {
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
    // Texture spectral3d: its volume, which the recorder before this one baked.
    const int kind = int(solidTextureOf(m.texture));
    const ImageHandle volume = isVolumeKind(kind) ? mesh.image(kSolidVolumeImage) : ImageHandle{};
    if (isObjectSpaceHeight(m)) {
        const ImageHandle level0 =
            recordObjectSpace(graph, mapping, volume, kind, target, desc, mesh);
        return mips_.record(graph, level0, desc, MipFilter::Box, name);
    }
    const Pipeline* p = &pipeline(kind);
    const BakeSize size{{int32_t(desc.width), int32_t(desc.height)}};
    const VkSampler sampler = volumeSampler_;
    struct Data {
        BufferHandle mapping;
        ImageHandle volume, target;
    };
    const ImageHandle level0 =
        graph
            .addPass<Data>(
                "bake " + name, PassKind::Compute,
                [&](PassBuilder& b, Data& d) {
                    d.mapping = b.read(mapping, Access::UniformCompute);
                    if (volume.valid()) d.volume = b.read(volume, Access::SampledCompute);
                    d.target = b.storageWrite(target, Subresource::mip(0));
                },
                [p, size, sampler](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
                    const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.mipView(d.target, 0),
                                                    VK_IMAGE_LAYOUT_GENERAL};
                    const VkDescriptorBufferInfo uniform{r.buffer(d.mapping), 0, VK_WHOLE_SIZE};
                    std::vector<VkWriteDescriptorSet> writes = {
                        imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
                        bufferWrite(2, &uniform, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)};
                    VkDescriptorImageInfo field{};
                    addVolumeWrite(writes, field, r, d.volume, sampler);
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
    DerivedImageRecorder r;
    r.plan = [this](const Material& m, const Image* height, const DerivedMesh& mesh) {
        return plan(m, height, mesh);
    };
    r.record = [this](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                      const ImageDesc& desc,
                      const DerivedMesh& mesh) { return record(g, m, height, target, desc, mesh); };
    return r;
}

DerivedImageRecorder proceduralHeightRecorder(Context& ctx, Allocator& allocator,
                                              SamplerCache& samplers, MipGenerator& mips,
                                              SpectralFieldSynth& spectral) {
    auto baker = std::make_shared<ProceduralHeightBaker>(ctx, allocator, samplers, mips, spectral);
    DerivedImageRecorder r;
    r.plan = [baker](const Material& m, const Image* height, const DerivedMesh& mesh) {
        return baker->plan(m, height, mesh);
    };
    r.record = [baker](RenderGraph& g, const Material& m, ImageHandle height, ImageHandle target,
                       const ImageDesc& desc, const DerivedMesh& mesh) {
        return baker->record(g, m, height, target, desc, mesh);
    };
    return r;
}

} // namespace texel
