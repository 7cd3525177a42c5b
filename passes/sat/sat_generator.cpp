#include "passes/sat/sat_generator.h"

#include "engine/core/error.h"
#include "engine/vk/check.h"
#include "passes/mipgen/storage_views.h"
#include "shaders/sat/columns.comp.h"
#include "shaders/sat/mean_rows.comp.h"
#include "shaders/sat/mean_total.comp.h"
#include "shaders/sat/rows.comp.h"
#include "shaders/sat/strip_offsets.comp.h"
#include "shaders/sat/strips.comp.h"
#include "shaders/sat/strips_blocked.comp.h"
#include "shaders/sat/strips_blocked4.comp.h"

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
struct StripParams {
    int32_t width, height;
    uint32_t channels;
    int32_t strips;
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

// strips_blocked.comp.glsl: K strips of 32 texels per workgroup (keep the two equal).
constexpr uint32_t kStripsK = 16;
// strips_blocked4.comp.glsl: the same for RGBA8.
constexpr uint32_t kStrips4K = 4;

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
    // The strip pass scans a workgroup of 8 with one subgroup operation: it needs subgroup
    // arithmetic in compute and subgroups of at least 8 (lavapipe: exactly 8).
    VkPhysicalDeviceSubgroupProperties sub{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &sub;
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &props);
    stripsSupported_ = sub.subgroupSize >= 8 &&
                       (sub.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) &&
                       (sub.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
    if (stripsSupported_) {
        stripOffsets_ =
            computePipeline(ctx, "sat strip offsets", spirvOf(spv_sat_strip_offsets_comp),
                            {SSBO, SSBO, SSBO}, sizeof(StripParams));
        strips_ = computePipeline(ctx, "sat strips", spirvOf(spv_sat_strips_comp),
                                  {SSBO, SSBO, SSBO, SSBO, SSBO}, sizeof(StripParams));
        stripsBlocked_ =
            computePipeline(ctx, "sat strips blocked", spirvOf(spv_sat_strips_blocked_comp),
                            {SSBO, SSBO, SSBO}, sizeof(StripParams));
        stripsBlocked4_ =
            computePipeline(ctx, "sat strips blocked rgba8", spirvOf(spv_sat_strips_blocked4_comp),
                            {SSBO, SSBO, SSBO}, sizeof(StripParams));
    }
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
    if (useStrips(desc, layout)) {
        result.table = recordStrips(graph, source, desc, layout, table, name);
        return result;
    }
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

bool SatGenerator::useStrips(const ImageDesc& desc, const SatLayout& layout) const {
    if (!stripsSupported_ || !layout.integer || !(desc.usage & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
        return false;
    if (desc.format == VK_FORMAT_R8_UNORM) return desc.width % 4 == 0;
    return desc.format == VK_FORMAT_R8G8B8A8_UNORM || desc.format == VK_FORMAT_R8G8B8A8_SRGB;
}

// The source image's bytes, tightly packed row-major, in a transient buffer (a transfer).
BufferHandle SatGenerator::copySourceBytes(RenderGraph& graph, ImageHandle source,
                                           const ImageDesc& desc, const SatLayout& layout,
                                           const std::string& name) {
    const uint32_t texelBytes = layout.channels == 1 ? 1 : 4;
    const VkDeviceSize srcBytes = VkDeviceSize(layout.width) * layout.height * texelBytes;
    BufferHandle bytes = graph.createBuffer(name + " SAT source bytes", {srcBytes, 0});
    struct Copy {
        ImageHandle src;
        BufferHandle dst;
    };
    return graph
        .addPass<Copy>(
            "sat copy source " + name, PassKind::Transfer,
            [&](PassBuilder& b, Copy& d) {
                d.src = b.transferSrc(source, Subresource::mip(0));
                d.dst = b.write(bytes, Access::TransferDst);
            },
            [desc](const PassResources& res, const Copy& d, VkCommandBuffer cmd) {
                VkBufferImageCopy region{};
                region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                region.imageExtent = {desc.width, desc.height, 1};
                vkCmdCopyImageToBuffer(cmd, res.image(d.src), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       res.buffer(d.dst), 1, &region);
            })
        .dst;
}

// The fast integer path: copy the source's bytes to a buffer (a transfer, ~memcpy), per-row
// exclusive sums of 32-texel strips, then one pass down each strip writing every entry once.
BufferHandle SatGenerator::recordStrips(RenderGraph& graph, ImageHandle source,
                                        const ImageDesc& desc, const SatLayout& layout,
                                        BufferHandle table, const std::string& name) {
    const StripParams params{int32_t(layout.width), int32_t(layout.height), layout.channels,
                             int32_t((layout.width + 31) / 32)};
    const VkDeviceSize offsetBytes =
        VkDeviceSize(params.strips) * layout.height * (layout.channels == 1 ? 4 : 16);

    const BufferHandle bytes = copySourceBytes(graph, source, desc, layout, name);

    BufferHandle offsets = graph.createBuffer(name + " SAT strip offsets", {offsetBytes, 0});
    struct Offsets {
        BufferHandle src, out;
    };
    offsets =
        graph
            .addPass<Offsets>(
                "sat strip offsets " + name, PassKind::Compute,
                [&](PassBuilder& b, Offsets& d) {
                    d.src = b.read(bytes, Access::StorageBufferReadCompute);
                    d.out = b.write(offsets, Access::StorageBufferWriteCompute);
                },
                [this, params](const PassResources& res, const Offsets& d, VkCommandBuffer cmd) {
                    const VkDescriptorBufferInfo src{res.buffer(d.src), 0, VK_WHOLE_SIZE};
                    const VkDescriptorBufferInfo out{res.buffer(d.out), 0, VK_WHOLE_SIZE};
                    const VkWriteDescriptorSet w[] = {bufferWrite(0, &src, SSBO),
                                                      bufferWrite(1, &out, SSBO),
                                                      bufferWrite(2, &out, SSBO)};
                    stripOffsets_.bind(cmd);
                    stripOffsets_.push(cmd, w);
                    stripOffsets_.pushConstants(cmd, params);
                    vkCmdDispatch(cmd, groups(uint32_t(params.height)), 1, 1);
                })
            .out;

    // Rows of whole blocks of K strips (R8: 16, RGBA8: 4) take the blocked shaders: a workgroup
    // owns K adjacent strips, so each row step touches K times more contiguous bytes.
    const uint32_t blockK = layout.channels == 1 ? kStripsK : kStrips4K;
    const bool blocked = layout.width % (32 * blockK) == 0;
    struct Strips {
        BufferHandle src, offsets, out;
    };
    return graph
        .addPass<Strips>(
            "sat strips " + name, PassKind::Compute,
            [&](PassBuilder& b, Strips& d) {
                d.src = b.read(bytes, Access::StorageBufferReadCompute);
                d.offsets = b.read(offsets, Access::StorageBufferReadCompute);
                d.out = b.write(table, Access::StorageBufferWriteCompute);
            },
            [this, params, layout, blocked, blockK](const PassResources& res, const Strips& d,
                                                    VkCommandBuffer cmd) {
                const VkDescriptorBufferInfo src{res.buffer(d.src), 0, VK_WHOLE_SIZE};
                const VkDescriptorBufferInfo off{res.buffer(d.offsets), 0, VK_WHOLE_SIZE};
                const VkDescriptorBufferInfo out{res.buffer(d.out), 0, layout.bytes};
                const VkWriteDescriptorSet w[] = {
                    bufferWrite(0, &src, SSBO), bufferWrite(1, &off, SSBO),
                    bufferWrite(2, &off, SSBO), bufferWrite(3, &out, SSBO),
                    bufferWrite(4, &out, SSBO)};
                if (blocked) {
                    const VkWriteDescriptorSet wb[] = {bufferWrite(0, &src, SSBO),
                                                       bufferWrite(1, &off, SSBO),
                                                       bufferWrite(2, &out, SSBO)};
                    const Pipeline& p = layout.channels == 1 ? stripsBlocked_ : stripsBlocked4_;
                    p.bind(cmd);
                    p.push(cmd, wb);
                    p.pushConstants(cmd, params);
                    vkCmdDispatch(cmd, uint32_t(params.strips) / blockK, 1, 1);
                    return;
                }
                strips_.bind(cmd);
                strips_.push(cmd, w);
                strips_.pushConstants(cmd, params);
                vkCmdDispatch(cmd, uint32_t(params.strips), 1, 1);
            })
        .out;
}

} // namespace texel
