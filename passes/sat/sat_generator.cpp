#include "passes/sat/sat_generator.h"

#include "engine/core/error.h"
#include "engine/vk/check.h"
#include "shaders/sat/columns.comp.h"
#include "shaders/sat/mean_rows.comp.h"
#include "shaders/sat/mean_total.comp.h"
#include "shaders/sat/rows.comp.h"
#include "shaders/sat/strip_offsets.comp.h"
#include "shaders/sat/strip_offsets_wide_32.comp.h"
#include "shaders/sat/strip_offsets_wide_64.comp.h"
#include "shaders/sat/strips.comp.h"
#include "shaders/sat/strips_lane.comp.h"
#include "shaders/sat/strips_lane4_32.comp.h"
#include "shaders/sat/strips_lane4_64.comp.h"
#include "shaders/sat/strips_wide_32.comp.h"
#include "shaders/sat/strips_wide_64.comp.h"

#include <algorithm>

namespace texel {

// The source image as the SAT shaders sample it: an sRGB image through the Image's stored-bytes
// (UNORM) view, so texelFetch returns the stored bytes.
struct SatSource {
    ImageHandle handle;
    ImageDesc desc;
    VkSampler sampler; // texelFetch ignores its state
};

// A buffer bound as Top and Bottom ranges: the first `total` bytes (the table may be larger),
// split at `bytes` (0: no split, Top and Bottom are both [0, total)).
struct SatSplit {
    VkDeviceSize bytes = 0, total = VK_WHOLE_SIZE;
};

namespace {

struct RowParams {
    int32_t width, height;
    uint32_t channels, floatMode;
    uint32_t splitWord; // rows/table: 32-bit words from here on are in the bottom binding
};
struct ColumnParams {
    int32_t columns, height;
    uint32_t vectors, floatMode;
    uint32_t splitWord;
};
struct StripParams {
    int32_t width, height;
    uint32_t channels;
    int32_t strips;
    int32_t splitRow; // RGBA8 tables: rows from here on are bound as a second buffer range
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

// columns.comp.glsl: 8-column groups of uvec4 columns per workgroup (keep the two equal).
constexpr uint32_t kColumnGroups = 32;
// strips_wide.comp.glsl: 128-texel groups per workgroup (keep the two equal).
constexpr uint32_t kWideGroups = 4;

constexpr VkDescriptorType SAMPLER = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                           SSBO = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

uint32_t groups(uint32_t n) {
    return (n + 7) / 8;
}

// What one shader binding of a SAT pass sees: the source (sampled), the pass's i-th input
// buffer, or its output buffer. A buffer may be bound twice (as uint[] and as uvec4[]). Buffers
// over maxStorageBufferRange (128 MB on lavapipe; a 4096^2 x4 table is 256 MB) are bound as two
// ranges split at SatSplit::bytes: Top = [0, split), Bottom = [split, end).
struct Bind {
    enum Kind { Image, In, Out } kind;
    uint32_t index = 0;
    enum Part { Whole, Top, Bottom } part = Whole;
};
constexpr Bind kImage{Bind::Image}, kIn0{Bind::In, 0}, kIn1{Bind::In, 1}, kOut{Bind::Out},
    kIn0Top{Bind::In, 0, Bind::Top}, kIn0Bottom{Bind::In, 0, Bind::Bottom},
    kOutTop{Bind::Out, 0, Bind::Top}, kOutBottom{Bind::Out, 0, Bind::Bottom};

// The shape every SAT compute pass shares: an optional sampled source, storage buffers in, one
// storage buffer out, push constants, one dispatch of `groupCount` workgroups. Returns the
// output's next version.
template <class Params>
BufferHandle computePass(RenderGraph& graph, const std::string& name, const Pipeline& pipeline,
                         const SatSource* source, std::vector<BufferHandle> in, BufferHandle out,
                         std::vector<Bind> bindings, Params params, uint32_t groupCount,
                         SatSplit split = {}) {
    struct Data {
        ImageHandle src;
        std::vector<BufferHandle> in;
        BufferHandle out;
    };
    const SatSource src = source ? *source : SatSource{};
    return graph
        .addPass<Data>(
            name, PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                if (src.handle.valid()) d.src = b.sample(src.handle, VK_SHADER_STAGE_COMPUTE_BIT);
                for (BufferHandle h : in)
                    d.in.push_back(b.read(h, Access::StorageBufferReadCompute));
                d.out = b.write(out, Access::StorageBufferWriteCompute);
            },
            [&pipeline, src, bindings, params, groupCount,
             split](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                VkDescriptorImageInfo image{};
                if (d.src.valid()) {
                    image.sampler = src.sampler;
                    image.imageView = isSrgbFormat(src.desc.format) ? res.storedBytesView(d.src)
                                                                    : res.view(d.src);
                    image.imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                }
                std::vector<VkDescriptorBufferInfo> buffers(bindings.size());
                std::vector<VkWriteDescriptorSet> writes;
                for (uint32_t i = 0; i < bindings.size(); ++i) {
                    const Bind& bind = bindings[i];
                    if (bind.kind == Bind::Image) {
                        writes.push_back(imageWrite(i, &image));
                        continue;
                    }
                    const BufferHandle h = bind.kind == Bind::Out ? d.out : d.in.at(bind.index);
                    buffers[i] = {res.buffer(h), 0, VK_WHOLE_SIZE};
                    if (bind.part != Bind::Whole) buffers[i].range = split.total;
                    if (split.bytes && bind.part == Bind::Top) buffers[i].range = split.bytes;
                    if (split.bytes && bind.part == Bind::Bottom)
                        buffers[i] = {res.buffer(h), split.bytes, split.total - split.bytes};
                    writes.push_back(bufferWrite(i, &buffers[i], SSBO));
                }
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, params);
                vkCmdDispatch(cmd, groupCount, 1, 1);
            })
        .out;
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
    // The strip pass scans a workgroup of 8 with one subgroup operation: it needs subgroup
    // arithmetic in compute and subgroups of at least 8 (lavapipe: exactly 8).
    VkPhysicalDeviceSubgroupProperties sub{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &sub;
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &props);
    maxStorageRange_ = props.properties.limits.maxStorageBufferRange;
    storageAlignment_ =
        std::max<VkDeviceSize>(1, props.properties.limits.minStorageBufferOffsetAlignment);
    stripsSupported_ = sub.subgroupSize >= 8 &&
                       (sub.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) &&
                       (sub.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
    VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO}; // texelFetch ignores its state
    s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    TEXEL_VK(vkCreateSampler(ctx.device(), &s, nullptr, &sampler_));
}

// The pipelines are made with the first table, not with the generator: every FrameRenderer has
// one, and most scenes (and most tests) never make a summed-area table.
void SatGenerator::createPipelines() {
    if (pipelinesMade_) return;
    pipelinesMade_ = true;
    Context& ctx = ctx_;
    rows_ = computePipeline(ctx, "sat rows", spirvOf(spv_sat_rows_comp),
                            {SAMPLER, SSBO, SSBO, SSBO, SSBO, SSBO}, sizeof(RowParams));
    columns_ =
        computePipeline(ctx, "sat columns", spirvOf(spv_sat_columns_comp),
                        {SSBO, SSBO, SSBO, SSBO, SSBO, SSBO, SSBO, SSBO}, sizeof(ColumnParams));
    meanRows_ = computePipeline(ctx, "sat mean rows", spirvOf(spv_sat_mean_rows_comp),
                                {SAMPLER, SSBO}, sizeof(MeanParams));
    meanTotal_ = computePipeline(ctx, "sat mean total", spirvOf(spv_sat_mean_total_comp),
                                 {SSBO, SSBO}, sizeof(MeanParams));
    if (stripsSupported_) {
        stripOffsets_ =
            computePipeline(ctx, "sat strip offsets", spirvOf(spv_sat_strip_offsets_comp),
                            {SSBO, SSBO, SSBO}, sizeof(StripParams));
        strips_ = computePipeline(ctx, "sat strips", spirvOf(spv_sat_strips_comp),
                                  {SSBO, SSBO, SSBO, SSBO, SSBO, SSBO}, sizeof(StripParams));
        stripOffsetsWide_ = computePipeline(ctx, "sat strip offsets wide",
                                            spirvOf(spv_sat_strip_offsets_wide_32_comp),
                                            {SSBO, SSBO, SSBO}, sizeof(StripParams));
        stripsWide_ = computePipeline(ctx, "sat strips wide", spirvOf(spv_sat_strips_wide_32_comp),
                                      {SSBO, SSBO, SSBO}, sizeof(StripParams));
        stripsLane_ = computePipeline(ctx, "sat strips lane", spirvOf(spv_sat_strips_lane_comp),
                                      {SSBO, SSBO, SSBO}, sizeof(StripParams));
        stripsLane4_ =
            computePipeline(ctx, "sat strips lane rgba8", spirvOf(spv_sat_strips_lane4_32_comp),
                            {SSBO, SSBO, SSBO, SSBO}, sizeof(StripParams));
        if (ctx.features().shaderInt64) {
            stripOffsetsWide64_ = computePipeline(ctx, "sat strip offsets wide int64",
                                                  spirvOf(spv_sat_strip_offsets_wide_64_comp),
                                                  {SSBO, SSBO, SSBO}, sizeof(StripParams));
            stripsWide64_ =
                computePipeline(ctx, "sat strips wide int64", spirvOf(spv_sat_strips_wide_64_comp),
                                {SSBO, SSBO, SSBO}, sizeof(StripParams));
            stripsLane4_64_ = computePipeline(ctx, "sat strips lane rgba8 int64",
                                              spirvOf(spv_sat_strips_lane4_64_comp),
                                              {SSBO, SSBO, SSBO, SSBO}, sizeof(StripParams));
        }
    }
}

SatGenerator::~SatGenerator() {
    vkDestroySampler(ctx_.device(), sampler_, nullptr);
}

SatGenerator::Result SatGenerator::record(RenderGraph& graph, ImageHandle source,
                                          const ImageDesc& desc, BufferHandle table,
                                          BufferHandle mean, const std::string& name) {
    createPipelines();
    const SatLayout layout = satLayout(desc, name);
    if (!layout.integer && !mean.valid())
        throw Error("summed-area table of '" + name + "': a float source needs a mean buffer");
    const SatSource src{source, desc, sampler_};

    Result result;
    if (useStrips(desc, layout)) {
        result.table = recordStrips(graph, src, layout, table, name);
        return result;
    }
    const MeanParams meanParams{int32_t(layout.width), int32_t(layout.height)};
    if (!layout.integer) {
        BufferHandle rowMeans =
            graph.createBuffer(name + " SAT row means", {VkDeviceSize(layout.height) * 16, 0});
        rowMeans = computePass(graph, "sat mean rows " + name, meanRows_, &src, {}, rowMeans,
                               {kImage, kOut}, meanParams, groups(layout.height));
        mean = computePass(graph, "sat mean " + name, meanTotal_, nullptr, {rowMeans}, mean,
                           {kIn0, kOut}, meanParams, 1);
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
    const SatSplit split = splitFor(layout, name);
    const uint32_t splitWord = split.bytes ? uint32_t(split.bytes / 4) : ~0u;
    rows = computePass(graph, "sat rows " + name, rows_, &src, {mean}, rows,
                       {kImage, kOutTop, kOutTop, kIn0, kOutBottom, kOutBottom},
                       RowParams{int32_t(layout.width), int32_t(layout.height), layout.channels,
                                 layout.integer ? 0u : 1u, splitWord},
                       groups(layout.height), split);
    const bool vectors = layout.channels == 4 || layout.width % 4 == 0;
    const uint32_t columns = layout.channels == 4 ? layout.width
                             : vectors            ? layout.width / 4
                                                  : layout.width;
    result.table = computePass(
        graph, "sat columns " + name, columns_, nullptr, {rows}, table,
        {kIn0Top, kIn0Top, kOutTop, kOutTop, kIn0Bottom, kIn0Bottom, kOutBottom, kOutBottom},
        ColumnParams{int32_t(columns), int32_t(layout.height), vectors ? 1u : 0u,
                     layout.integer ? 0u : 1u, splitWord},
        vectors ? (columns + 8 * kColumnGroups - 1) / (8 * kColumnGroups) : groups(columns), split);
    return result;
}

// Tables (and the scans' rows buffer, the same size) over one storage binding's range are bound
// as two ranges split at a row boundary; two always suffice for 8-bit sources (<= 256 MB, the
// limit is >= 128 MB). Larger float tables are refused.
SatSplit SatGenerator::splitFor(const SatLayout& layout, const std::string& name) const {
    if (layout.bytes <= maxStorageRange_) return {0, layout.bytes};
    const VkDeviceSize rowBytes = VkDeviceSize(layout.width) * layout.channels * 4;
    VkDeviceSize rows = maxStorageRange_ / rowBytes;
    while (rows > 0 && (rows * rowBytes) % storageAlignment_ != 0)
        --rows;
    if (rows == 0 || layout.bytes - rows * rowBytes > maxStorageRange_)
        throw InputError("summed-area table of '" + name + "': " + std::to_string(layout.bytes) +
                         " bytes are more than two storage-buffer bindings of " +
                         std::to_string(maxStorageRange_) + " bytes");
    return {rows * rowBytes, layout.bytes};
}

bool SatGenerator::useStrips(const ImageDesc& desc, const SatLayout& layout) const {
    if (!stripsSupported_ || !layout.integer || !(desc.usage & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
        return false;
    if (desc.format == VK_FORMAT_R8_UNORM) return desc.width % 4 == 0;
    return desc.format == VK_FORMAT_R8G8B8A8_UNORM || desc.format == VK_FORMAT_R8G8B8A8_SRGB;
}

// The source image's bytes, tightly packed row-major, in a transient buffer (a transfer).
BufferHandle SatGenerator::copySourceBytes(RenderGraph& graph, const SatSource& src,
                                           const SatLayout& layout, const std::string& name) {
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
                d.src = b.transferSrc(src.handle, Subresource::mip(0));
                d.dst = b.write(bytes, Access::TransferDst);
            },
            [extent = VkExtent3D{layout.width, layout.height, 1}](
                const PassResources& res, const Copy& d, VkCommandBuffer cmd) {
                VkBufferImageCopy region{};
                region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                region.imageExtent = extent;
                vkCmdCopyImageToBuffer(cmd, res.image(d.src), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       res.buffer(d.dst), 1, &region);
            })
        .dst;
}

// The fast integer path: copy the source's bytes to a buffer (a transfer, ~memcpy), per-row
// exclusive sums of 32-texel strips, then one pass down the strips writing every entry once.
BufferHandle SatGenerator::recordStrips(RenderGraph& graph, const SatSource& src,
                                        const SatLayout& layout, BufferHandle table,
                                        const std::string& name) {
    const SatSplit split = splitFor(layout, name);
    const StripParams params{
        int32_t(layout.width), int32_t(layout.height), layout.channels,
        int32_t((layout.width + 31) / 32),
        int32_t(split.bytes ? split.bytes / (VkDeviceSize(layout.width) * layout.channels * 4)
                            : layout.height)};
    const BufferHandle bytes = copySourceBytes(graph, src, layout, name);
    const VkDeviceSize offsetBytes =
        VkDeviceSize(params.strips) * layout.height * (layout.channels == 1 ? 4 : 16);
    BufferHandle offsets = graph.createBuffer(name + " SAT strip offsets", {offsetBytes, 0});
    // Rows of whole uvec4s (R8: width % 16, RGBA8: width % 4) are read 16 bytes at a time.
    const bool wideRows = layout.width % (layout.channels == 1 ? 16 : 4) == 0;
    // 64-bit accesses where the device has them (the *64 pipelines exist only then).
    const bool access64 = !access32Only_ && ctx_.features().shaderInt64;
    offsets =
        computePass(graph, "sat strip offsets " + name,
                    !wideRows  ? stripOffsets_
                    : access64 ? stripOffsetsWide64_
                               : stripOffsetsWide_,
                    nullptr, {bytes}, offsets, {kIn0, kOut, kOut}, params, groups(layout.height));

    // R8 rows of whole 512-texel blocks: strips_wide.comp.glsl (a workgroup per block, 16-byte
    // loads, stores of adjacent invocations adjacent). Other rows of whole strips: an invocation
    // per strip (strips_lane*.comp.glsl, 16-byte loads, no subgroup scan). Otherwise a workgroup
    // per strip with a subgroup scan (strips.comp.glsl).
    const uint32_t strips = uint32_t(params.strips);
    if (layout.width % (128 * kWideGroups) == 0 && layout.channels == 1)
        return computePass(graph, "sat strips " + name, access64 ? stripsWide64_ : stripsWide_,
                           nullptr, {bytes, offsets}, table, {kIn0, kIn1, kOutTop}, params,
                           layout.width / (128 * kWideGroups), split);
    if (layout.width % 32 == 0 && layout.channels == 1)
        return computePass(graph, "sat strips " + name, stripsLane_, nullptr, {bytes, offsets},
                           table, {kIn0, kIn1, kOutTop}, params, groups(strips), split);
    if (layout.width % 32 == 0)
        return computePass(graph, "sat strips " + name, access64 ? stripsLane4_64_ : stripsLane4_,
                           nullptr, {bytes, offsets}, table, {kIn0, kIn1, kOutTop, kOutBottom},
                           params, groups(strips), split);
    return computePass(graph, "sat strips " + name, strips_, nullptr, {bytes, offsets}, table,
                       {kIn0, kIn1, kIn1, kOutTop, kOutTop, kOutBottom}, params, strips, split);
}

} // namespace texel
