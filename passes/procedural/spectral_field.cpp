#include "passes/procedural/spectral_field.h"

#include "engine/core/error.h"
#include "engine/scene/solid_texture.h"
#include "passes/height/height_image_pass.h"
#include "shaders/procedural/fft_stage.comp.h"
#include "shaders/procedural/spectral_field.comp.h"
#include "shaders/procedural/spectral_spectrum.comp.h"
#include "shaders/procedural/spectral_volume_r16f.comp.h"
#include "shaders/procedural/spectral_volume_r8.comp.h"
#include "shaders/procedural/spectral_volume_rgba16f.comp.h"

#include <cmath>
#include <cstdio>

namespace texel {
namespace {

struct SpectrumParams {
    uint32_t n, seed;
    float beta;
};
struct StageParams {
    uint32_t n, p, elementStride, lineStride, sliceStride;
};
struct FieldParams {
    uint32_t n;
    float scale;
};

Pipeline computePipeline(Context& ctx, const char* name, std::span<const uint32_t> code,
                         std::vector<DescriptorBinding> bindings, uint32_t pushBytes) {
    ComputePipelineDesc d;
    d.name = name;
    d.shader = {code, VK_SHADER_STAGE_COMPUTE_BIT};
    d.bindings = std::move(bindings);
    d.pushConstantBytes = pushBytes;
    return createComputePipeline(ctx, d);
}

DescriptorBinding storageBuffer(uint32_t binding) {
    return {binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT};
}

uint32_t groups(uint32_t n) {
    return (n + 7) / 8;
}

} // namespace

SpectralField spectralFieldOf(const Material& m) {
    if (solidTextureOf(m.texture) == SolidTexture::Spectral3d)
        return {uint32_t(m.params.integer("solid_resolution")), m.params.number("spectral_beta"),
                uint32_t(m.params.integer("solid_seed")), 3};
    return {uint32_t(m.params.integer("spectral_size")), m.params.number("spectral_beta"),
            uint32_t(m.params.integer("solid_seed"))};
}

double spectralFieldSigma(const SpectralField& f) {
    const int n = int(f.size), depth = f.dimensions == 3 ? n : 1;
    double sum = 0.0;
    for (int z = 0; z < depth; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double fx = x >= n / 2 ? x - n : x, fy = y >= n / 2 ? y - n : y;
                const double fz = z >= n / 2 ? z - n : z;
                const double f2 = fx * fx + fy * fy + fz * fz;
                if (f2 > 0.0) sum += std::pow(f2, -0.5 * f.beta); // |F|^2 = (f^2)^(-beta/2)
            }
    return std::sqrt(sum / 2.0);
}

SpectralFieldSynth::SpectralFieldSynth(Context& ctx) : ctx_(ctx) {}

// Made on the first synthesis: most scenes have no spectral texture, and a FrameRenderer should
// not pay for pipelines it never uses.
const SpectralFieldSynth::Pipelines& SpectralFieldSynth::pipelines() {
    if (!pipelines_) {
        const DescriptorBinding image{1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                      VK_SHADER_STAGE_COMPUTE_BIT};
        pipelines_ = std::make_unique<Pipelines>(Pipelines{
            computePipeline(ctx_, "spectral spectrum",
                            spirvOf(spv_procedural_spectral_spectrum_comp), {storageBuffer(0)},
                            sizeof(SpectrumParams)),
            computePipeline(ctx_, "fft stage", spirvOf(spv_procedural_fft_stage_comp),
                            {storageBuffer(0), storageBuffer(1)}, sizeof(StageParams)),
            computePipeline(ctx_, "spectral field", spirvOf(spv_procedural_spectral_field_comp),
                            {storageBuffer(0), image}, sizeof(FieldParams)),
            // A volume's last step by its format: one grey channel (solid_volume.h's), 16-bit
            // float or 8-bit UNORM, or RGBA16F (tests/conformance/spectral_readback.h).
            computePipeline(ctx_, "spectral volume",
                            spirvOf(spv_procedural_spectral_volume_rgba16f_comp),
                            {storageBuffer(0), image}, sizeof(FieldParams)),
            computePipeline(ctx_, "spectral volume r16f",
                            spirvOf(spv_procedural_spectral_volume_r16f_comp),
                            {storageBuffer(0), image}, sizeof(FieldParams)),
            computePipeline(ctx_, "spectral volume r8",
                            spirvOf(spv_procedural_spectral_volume_r8_comp),
                            {storageBuffer(0), image}, sizeof(FieldParams))});
    }
    return *pipelines_;
}

ImageHandle SpectralFieldSynth::record(RenderGraph& graph, const SpectralField& f,
                                       ImageHandle target) {
    const uint32_t n = f.size;
    if (n < 2 || (n & (n - 1)) != 0)
        throw Error("spectral field: size " + std::to_string(n) + " is not a power of two");
    if (f.dimensions != 2 && f.dimensions != 3)
        throw Error("spectral field: " + std::to_string(f.dimensions) + " dimensions");
    const bool volume = f.dimensions == 3;
    const uint32_t depth = volume ? n : 1; // slices
    const std::string name = "spectral " + graph.name(target);
    BufferDesc desc;
    desc.size = VkDeviceSize(n) * n * depth * 2 * sizeof(float);
    desc.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    BufferHandle buffers[2] = {graph.createBuffer(name + " A", desc),
                               graph.createBuffer(name + " B", desc)};
    struct Write {
        BufferHandle out;
    };
    const Pipelines& made = pipelines();
    const Pipeline* spectrum = &made.spectrum;
    const SpectrumParams sp{n, f.seed, float(f.beta)};
    buffers[0] = graph
                     .addPass<Write>(
                         name + ": spectrum", PassKind::Compute,
                         [&](PassBuilder& b, Write& d) {
                             d.out = b.write(buffers[0], Access::StorageBufferWriteCompute);
                         },
                         [spectrum, sp, n, depth](const PassResources& r, const Write& d,
                                                  VkCommandBuffer cmd) {
                             const VkDescriptorBufferInfo out{r.buffer(d.out), 0, VK_WHOLE_SIZE};
                             const VkWriteDescriptorSet w =
                                 bufferWrite(0, &out, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
                             spectrum->bind(cmd);
                             spectrum->push(cmd, {&w, 1});
                             spectrum->pushConstants(cmd, sp);
                             vkCmdDispatch(cmd, groups(n), groups(n), depth);
                         })
                     .out;
    // Rows, then columns (then depth): log2 n stages each, from buffer `from` into the other.
    // Strides (element, line, slice) per axis: fft_stage.comp.glsl.
    const uint32_t n2 = n * n;
    const std::vector<StageParams> axes =
        volume ? std::vector<StageParams>{{n, 0, 1, n, n2}, {n, 0, n, 1, n2}, {n, 0, n2, 1, n}}
               : std::vector<StageParams>{{n, 0, 1, n, 0}, {n, 0, n, 1, 0}};
    const char* axisNames[] = {": rows p=", ": columns p=", ": depth p="};
    struct Stage {
        BufferHandle in, out;
    };
    const Pipeline* stage = &made.stage;
    int from = 0;
    for (size_t axis = 0; axis < axes.size(); ++axis)
        for (uint32_t p = 1; p < n; p *= 2) {
            StageParams params = axes[axis];
            params.p = p;
            const int to = 1 - from;
            buffers[to] =
                graph
                    .addPass<Stage>(
                        name + axisNames[axis] + std::to_string(p), PassKind::Compute,
                        [&](PassBuilder& b, Stage& d) {
                            d.in = b.read(buffers[from], Access::StorageBufferReadCompute);
                            d.out = b.write(buffers[to], Access::StorageBufferWriteCompute);
                        },
                        [stage, params, depth](const PassResources& r, const Stage& d,
                                               VkCommandBuffer cmd) {
                            const VkDescriptorBufferInfo in{r.buffer(d.in), 0, VK_WHOLE_SIZE};
                            const VkDescriptorBufferInfo out{r.buffer(d.out), 0, VK_WHOLE_SIZE};
                            const VkWriteDescriptorSet w[2] = {
                                bufferWrite(0, &in, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                                bufferWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)};
                            stage->bind(cmd);
                            stage->push(cmd, {w, 2});
                            stage->pushConstants(cmd, params);
                            vkCmdDispatch(cmd, groups(params.n / 2), groups(params.n), depth);
                        })
                    .out;
            from = to;
        }
    struct Field {
        BufferHandle in;
        ImageHandle out;
    };
    const VkFormat format = graph.imageDesc(target).format;
    const Pipeline* field = !volume                          ? &made.field
                            : format == VK_FORMAT_R16_SFLOAT ? &made.volumeR16f
                            : format == VK_FORMAT_R8_UNORM   ? &made.volumeR8
                                                             : &made.volume;
    const FieldParams fp{n, float(1.0 / (6.0 * spectralFieldSigma(f)))};
    return graph
        .addPass<Field>(
            name + ": height", PassKind::Compute,
            [&](PassBuilder& b, Field& d) {
                d.in = b.read(buffers[from], Access::StorageBufferReadCompute);
                d.out = b.storageWrite(target, Subresource::mip(0)); // a height's chain follows
            },
            [field, fp, volume](const PassResources& r, const Field& d, VkCommandBuffer cmd) {
                const VkDescriptorBufferInfo in{r.buffer(d.in), 0, VK_WHOLE_SIZE};
                const VkDescriptorImageInfo out{VK_NULL_HANDLE, r.mipView(d.out, 0),
                                                VK_IMAGE_LAYOUT_GENERAL};
                const VkWriteDescriptorSet w[2] = {
                    bufferWrite(0, &in, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                field->bind(cmd);
                field->push(cmd, {w, 2});
                field->pushConstants(cmd, fp);
                if (volume) {
                    const uint32_t g = (fp.n + 3) / 4;
                    vkCmdDispatch(cmd, g, g, g);
                } else {
                    vkCmdDispatch(cmd, groups(fp.n), groups(fp.n), 1);
                }
            })
        .out;
}

std::optional<DerivedImage> SpectralFieldSynth::plan(const Material& m, const Image*) const {
    if (solidTextureOf(m.texture) != SolidTexture::Spectral) return std::nullopt;
    const SpectralField f = spectralFieldOf(m);
    const uint32_t limit = ctx_.features().maxImageDimension2D;
    if (f.size > limit)
        throw InputError("'material.spectral_size' " + std::to_string(f.size) +
                         " is over the device's largest 2D image side, " + std::to_string(limit));
    char key[96];
    std::snprintf(key, sizeof key, "spectral %u %.9g %u", f.size, f.beta, f.seed);
    DerivedImage d;
    d.param = kSpectralFieldImage;
    d.key = key;
    d.name = "spectral field " + std::to_string(f.size) + "^2";
    d.desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    d.desc.width = d.desc.height = f.size;
    d.desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    return d;
}

ImageHandle SpectralFieldSynth::record(RenderGraph& graph, const Material& m, ImageHandle,
                                       ImageHandle target, const ImageDesc&) {
    return record(graph, spectralFieldOf(m), target);
}

DerivedImageRecorder SpectralFieldSynth::recorder() {
    return derivedImageRecorder(*this);
}

} // namespace texel
