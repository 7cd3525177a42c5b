#include "passes/sat/sat_generator.h"

#include "engine/core/error.h"
#include "engine/vk/check.h"
#include "passes/mipgen/storage_views.h"
#include "shaders/sat/columns.comp.h"
#include "shaders/sat/mean_rows.comp.h"
#include "shaders/sat/mean_total.comp.h"
#include "shaders/sat/rows.comp.h"

#include <memory>

namespace texel {
namespace {

struct RowParams {
    int32_t width, height;
    uint32_t channels, floatMode;
};
struct ColumnParams {
    int32_t columns, height;
    uint32_t vectors, floatMode;
};
struct MeanParams {
    int32_t width, height;
};

Pipeline computePipeline(Context& ctx, const char* name, std::span<const uint32_t> spirv,
                         std::vector<VkDescriptorType> bindings, uint32_t pushBytes) {
    ComputePipelineDesc d;
    d.name = name;
    d.shader = {spirv, VK_SHADER_STAGE_COMPUTE_BIT};
    for (uint32_t i = 0; i < bindings.size(); ++i)
        d.bindings.push_back({i, bindings[i], VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantBytes = pushBytes;
    return createComputePipeline(ctx, d);
}

constexpr VkDescriptorType SAMPLER = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                           SSBO = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

uint32_t groups(uint32_t n) {
    return (n + 7) / 8;
}

} // namespace

SatLayout satLayout(const ImageDesc& d, const std::string& name) {
    const std::string what = "summed-area table of '" + name + "': ";
    SatLayout l;
    l.width = d.width;
    l.height = d.height;
    switch (d.format) {
    case VK_FORMAT_R8_UNORM:
        l.channels = 1;
        break;
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
        l.channels = 4;
        break;
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
        l.channels = 1, l.integer = false;
        break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        l.channels = 4, l.integer = false;
        break;
    default:
        throw InputError(what + "format " + std::to_string(int(d.format)) +
                         " is not supported (R8, R8G8, RGBA8, R16F, R32F, RGBA16F, RGBA32F are)");
    }
    if (d.width == 0 || d.height == 0)
        throw InputError(what + "size " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                         " is empty");
    // uint32 is exact while 255 * width * height < 2^32; 4096 x 4096 is the documented bound.
    if (l.integer && uint64_t(d.width) * d.height > 4096ull * 4096ull)
        throw InputError(what + std::to_string(d.width) + "x" + std::to_string(d.height) +
                         " has more than 4096x4096 texels, where uint32 sums could overflow");
    if (d.kind != ImageKind::Image2D || d.layers != 1)
        throw InputError(what + "only single-layer 2D images are supported");
    if (d.format == VK_FORMAT_R8G8B8A8_SRGB && !d.mutableFormat)
        throw InputError(what + "an sRGB image needs mutableFormat = true (its bytes are read "
                                "through a UNORM view)");
    l.bytes = VkDeviceSize(l.width) * l.height * l.channels * 4;
    return l;
}

SatGenerator::SatGenerator(Context& ctx) : ctx_(ctx) {
    rows_ = computePipeline(ctx, "sat rows", spirvOf(spv_sat_rows_comp),
                            {SAMPLER, SSBO, SSBO, SSBO}, sizeof(RowParams));
    columns_ = computePipeline(ctx, "sat columns", spirvOf(spv_sat_columns_comp),
                               {SSBO, SSBO, SSBO, SSBO}, sizeof(ColumnParams));
    meanRows_ = computePipeline(ctx, "sat mean rows", spirvOf(spv_sat_mean_rows_comp),
                                {SAMPLER, SSBO}, sizeof(MeanParams));
    meanTotal_ = computePipeline(ctx, "sat mean total", spirvOf(spv_sat_mean_total_comp),
                                 {SSBO, SSBO}, sizeof(MeanParams));
    VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO}; // texelFetch ignores its state
    s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    TEXEL_VK(vkCreateSampler(ctx.device(), &s, nullptr, &sampler_));
}

SatGenerator::~SatGenerator() {
    vkDestroySampler(ctx_.device(), sampler_, nullptr);
}

SatGenerator::Result SatGenerator::record(RenderGraph& graph, ImageHandle source,
                                          const ImageDesc& desc, BufferHandle table,
                                          BufferHandle mean, const std::string& name) {
    const SatLayout layout = satLayout(desc, name);
    if (!layout.integer && !mean.valid())
        throw Error("summed-area table of '" + name + "': a float source needs a mean buffer");
    const bool srgb = desc.format == VK_FORMAT_R8G8B8A8_SRGB;
    // An sRGB source is read through a UNORM view: the table sums its stored bytes.
    auto views = std::make_shared<StorageViews>(ctx_.device());

    Result result;
    if (!layout.integer) {
        BufferHandle rowMeans =
            graph.createBuffer(name + " SAT row means", {VkDeviceSize(layout.height) * 16, 0});
        struct RowMeans {
            ImageHandle src;
            BufferHandle out;
        };
        rowMeans =
            graph
                .addPass<RowMeans>(
                    "sat mean rows " + name, PassKind::Compute,
                    [&](PassBuilder& b, RowMeans& d) {
                        d.src = b.sample(source, VK_SHADER_STAGE_COMPUTE_BIT);
                        d.out = b.write(rowMeans, Access::StorageBufferWriteCompute);
                    },
                    [this, layout](const PassResources& res, const RowMeans& d,
                                   VkCommandBuffer cmd) {
                        const VkDescriptorImageInfo src{sampler_, res.view(d.src),
                                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                        const VkDescriptorBufferInfo out{res.buffer(d.out), 0, VK_WHOLE_SIZE};
                        const VkWriteDescriptorSet w[] = {imageWrite(0, &src),
                                                          bufferWrite(1, &out, SSBO)};
                        meanRows_.bind(cmd);
                        meanRows_.push(cmd, w);
                        meanRows_.pushConstants(
                            cmd, MeanParams{int32_t(layout.width), int32_t(layout.height)});
                        vkCmdDispatch(cmd, groups(layout.height), 1, 1);
                    })
                .out;
        struct Total {
            BufferHandle in, out;
        };
        mean =
            graph
                .addPass<Total>(
                    "sat mean " + name, PassKind::Compute,
                    [&](PassBuilder& b, Total& d) {
                        d.in = b.read(rowMeans, Access::StorageBufferReadCompute);
                        d.out = b.write(mean, Access::StorageBufferWriteCompute);
                    },
                    [this, layout](const PassResources& res, const Total& d, VkCommandBuffer cmd) {
                        const VkDescriptorBufferInfo in{res.buffer(d.in), 0, VK_WHOLE_SIZE};
                        const VkDescriptorBufferInfo out{res.buffer(d.out), 0, 16};
                        const VkWriteDescriptorSet w[] = {bufferWrite(0, &in, SSBO),
                                                          bufferWrite(1, &out, SSBO)};
                        meanTotal_.bind(cmd);
                        meanTotal_.push(cmd, w);
                        meanTotal_.pushConstants(
                            cmd, MeanParams{int32_t(layout.width), int32_t(layout.height)});
                        vkCmdDispatch(cmd, 1, 1, 1);
                    })
                .out;
        result.mean = mean;
    } else {
        // The rows shader reads a mean only in float mode, but a bound buffer is still needed.
        mean = graph.createBuffer(name + " SAT unused mean", {16, 0});
        struct Zero {
            BufferHandle out;
        };
        mean = graph
                   .addPass<Zero>(
                       "sat zero mean " + name, PassKind::Transfer,
                       [&](PassBuilder& b, Zero& d) { d.out = b.write(mean, Access::TransferDst); },
                       [](const PassResources& res, const Zero& d, VkCommandBuffer cmd) {
                           vkCmdFillBuffer(cmd, res.buffer(d.out), 0, 16, 0);
                       })
                   .out;
    }

    BufferHandle rows = graph.createBuffer(name + " SAT rows", {layout.bytes, 0});
    struct Rows {
        ImageHandle src;
        BufferHandle mean, out;
    };
    rows = graph
               .addPass<Rows>(
                   "sat rows " + name, PassKind::Compute,
                   [&](PassBuilder& b, Rows& d) {
                       d.src = b.sample(source, VK_SHADER_STAGE_COMPUTE_BIT);
                       d.mean = b.read(mean, Access::StorageBufferReadCompute);
                       d.out = b.write(rows, Access::StorageBufferWriteCompute);
                   },
                   [this, layout, views, desc, srgb](const PassResources& res, const Rows& d,
                                                     VkCommandBuffer cmd) {
                       const VkImageView view =
                           srgb ? views->sampled2D(res.context(), res.image(d.src), desc)
                                : res.view(d.src);
                       const VkDescriptorImageInfo src{sampler_, view,
                                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                       const VkDescriptorBufferInfo out{res.buffer(d.out), 0, layout.bytes};
                       const VkDescriptorBufferInfo m{res.buffer(d.mean), 0, 16};
                       const VkWriteDescriptorSet w[] = {
                           imageWrite(0, &src), bufferWrite(1, &out, SSBO),
                           bufferWrite(2, &out, SSBO), bufferWrite(3, &m, SSBO)};
                       rows_.bind(cmd);
                       rows_.push(cmd, w);
                       rows_.pushConstants(cmd,
                                           RowParams{int32_t(layout.width), int32_t(layout.height),
                                                     layout.channels, layout.integer ? 0u : 1u});
                       vkCmdDispatch(cmd, groups(layout.height), 1, 1);
                   })
               .out;

    struct Columns {
        BufferHandle in, out;
    };
    result.table =
        graph
            .addPass<Columns>(
                "sat columns " + name, PassKind::Compute,
                [&](PassBuilder& b, Columns& d) {
                    d.in = b.read(rows, Access::StorageBufferReadCompute);
                    d.out = b.write(table, Access::StorageBufferWriteCompute);
                },
                [this, layout](const PassResources& res, const Columns& d, VkCommandBuffer cmd) {
                    const bool vectors = layout.channels == 4 || layout.width % 4 == 0;
                    const uint32_t columns = layout.channels == 4 ? layout.width
                                             : vectors            ? layout.width / 4
                                                                  : layout.width;
                    const VkDescriptorBufferInfo in{res.buffer(d.in), 0, layout.bytes};
                    const VkDescriptorBufferInfo out{res.buffer(d.out), 0, layout.bytes};
                    const VkWriteDescriptorSet w[] = {
                        bufferWrite(0, &in, SSBO), bufferWrite(1, &in, SSBO),
                        bufferWrite(2, &out, SSBO), bufferWrite(3, &out, SSBO)};
                    columns_.bind(cmd);
                    columns_.push(cmd, w);
                    columns_.pushConstants(
                        cmd, ColumnParams{int32_t(columns), int32_t(layout.height),
                                          vectors ? 1u : 0u, layout.integer ? 0u : 1u});
                    vkCmdDispatch(cmd, groups(columns), 1, 1);
                })
            .out;
    return result;
}

} // namespace texel
