#include "passes/mipgen/mip_generator.h"

#include "engine/core/error.h"
#include "shaders/mipgen/downsample_levels3_rgba16f.comp.h"
#include "shaders/mipgen/downsample_levels3_rgba32f.comp.h"
#include "shaders/mipgen/downsample_levels3_rgba8.comp.h"
#include "shaders/mipgen/downsample_levels3_rgba8_srgb.comp.h"
#include "shaders/mipgen/downsample_rgba16f.comp.h"
#include "shaders/mipgen/downsample_rgba16f_even.comp.h"
#include "shaders/mipgen/downsample_rgba32f.comp.h"
#include "shaders/mipgen/downsample_rgba32f_even.comp.h"
#include "shaders/mipgen/downsample_rgba8.comp.h"
#include "shaders/mipgen/downsample_rgba8_even.comp.h"
#include "shaders/mipgen/downsample_rgba8_srgb.comp.h"
#include "shaders/mipgen/downsample_rgba8_srgb_even.comp.h"
#include "shaders/mipgen/lanczos_columns.comp.h"
#include "shaders/mipgen/lanczos_rows_rgba16f.comp.h"
#include "shaders/mipgen/lanczos_rows_rgba32f.comp.h"
#include "shaders/mipgen/lanczos_rows_rgba8.comp.h"

#include <algorithm>
#include <initializer_list>

namespace texel {
namespace {

struct DownsampleParams {
    int32_t srcSize[2];
    int32_t dstSize[2];
    uint32_t filter;
    uint32_t srgb;
};

bool supportedFormat(VkFormat f) {
    return f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_R8G8B8A8_UNORM ||
           f == VK_FORMAT_R16G16B16A16_SFLOAT || f == VK_FORMAT_R32G32B32A32_SFLOAT;
}

struct Levels3Params {
    int32_t dstSize[2]; // of the third level written
};

// Binds `views` as storage images 0..n-1, pushes `params` and dispatches `groups` (x, y) times
// every layer: the shape of every mipgen pass.
template <class Params>
void dispatchOverViews(VkCommandBuffer cmd, const Pipeline& pipeline,
                       std::initializer_list<VkImageView> views, const Params& params,
                       VkExtent2D groups, uint32_t layers) {
    VkDescriptorImageInfo infos[4];
    VkWriteDescriptorSet writes[4];
    uint32_t n = 0;
    for (VkImageView v : views) {
        infos[n] = {VK_NULL_HANDLE, v, VK_IMAGE_LAYOUT_GENERAL};
        writes[n] = imageWrite(n, &infos[n], VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
        ++n;
    }
    pipeline.bind(cmd);
    pipeline.push(cmd, std::span<const VkWriteDescriptorSet>(writes, n));
    pipeline.pushConstants(cmd, params);
    vkCmdDispatch(cmd, groups.width, groups.height, layers);
}

} // namespace

const char* mipFilterName(MipFilter f) {
    switch (f) {
    case MipFilter::Box:
        return "box";
    case MipFilter::Lanczos:
        return "lanczos";
    case MipFilter::Min:
        return "min";
    case MipFilter::Max:
        return "max";
    }
    return "?";
}

MipFilter parseMipFilter(const std::string& name) {
    for (MipFilter f : {MipFilter::Box, MipFilter::Lanczos, MipFilter::Min, MipFilter::Max})
        if (name == mipFilterName(f)) return f;
    throw InputError("mip filter '" + name + "' is not one of box, lanczos, min, max");
}

MipGenerator::MipGenerator(Context& ctx) : ctx_(ctx) {}

void MipGenerator::prepareImage(ImageDesc& desc) {
    desc.usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    if (isSrgbFormat(desc.format)) desc.mutableFormat = true; // written through UNORM views
}

// A compute pipeline with `storageImages` storage-image bindings, made on first use and kept by
// name: one small shader per format and path (llvmpipe pays for a shader's size in every
// workgroup; docs/antialiasing.md).
const Pipeline& MipGenerator::pipeline(const std::string& name, std::span<const uint32_t> code,
                                       uint32_t storageImages, uint32_t pushConstantBytes) {
    auto it = pipelines_.find(name);
    if (it != pipelines_.end()) return it->second;
    ComputePipelineDesc d;
    d.name = name;
    d.shader = {code, VK_SHADER_STAGE_COMPUTE_BIT};
    for (uint32_t b = 0; b < storageImages; ++b)
        d.bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantBytes = pushConstantBytes;
    return pipelines_.emplace(name, createComputePipeline(ctx_, d)).first->second;
}

// The box/min/max shader for a format and path (even: both source sizes even, box filter).
const Pipeline& MipGenerator::boxPipeline(VkFormat format, bool even) {
    std::span<const uint32_t> code;
    switch (format) {
    case VK_FORMAT_R8G8B8A8_SRGB:
        code = even ? spirvOf(spv_mipgen_downsample_rgba8_srgb_even_comp)
                    : spirvOf(spv_mipgen_downsample_rgba8_srgb_comp);
        break;
    case VK_FORMAT_R8G8B8A8_UNORM:
        code = even ? spirvOf(spv_mipgen_downsample_rgba8_even_comp)
                    : spirvOf(spv_mipgen_downsample_rgba8_comp);
        break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        code = even ? spirvOf(spv_mipgen_downsample_rgba16f_even_comp)
                    : spirvOf(spv_mipgen_downsample_rgba16f_comp);
        break;
    default:
        code = even ? spirvOf(spv_mipgen_downsample_rgba32f_even_comp)
                    : spirvOf(spv_mipgen_downsample_rgba32f_comp);
        break;
    }
    return pipeline(std::string("mipgen downsample ") + (even ? "even " : "") +
                        std::to_string(int(format)),
                    code, 2, sizeof(DownsampleParams));
}

// The three-levels-per-dispatch box shader of a format (downsample_levels3.comp.glsl): the source
// level, then the three levels written.
const Pipeline& MipGenerator::levels3Pipeline(VkFormat format) {
    std::span<const uint32_t> code;
    switch (format) {
    case VK_FORMAT_R8G8B8A8_SRGB:
        code = spirvOf(spv_mipgen_downsample_levels3_rgba8_srgb_comp);
        break;
    case VK_FORMAT_R8G8B8A8_UNORM:
        code = spirvOf(spv_mipgen_downsample_levels3_rgba8_comp);
        break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        code = spirvOf(spv_mipgen_downsample_levels3_rgba16f_comp);
        break;
    default:
        code = spirvOf(spv_mipgen_downsample_levels3_rgba32f_comp);
        break;
    }
    return pipeline("mipgen downsample levels3 " + std::to_string(int(format)), code, 4,
                    sizeof(Levels3Params));
}

// The horizontal Lanczos shader for a source format (lanczos_rows.comp.glsl).
const Pipeline& MipGenerator::lanczosRowsPipeline(VkFormat format) {
    return pipeline(
        "mipgen lanczos rows " + std::to_string(int(format)),
        format == VK_FORMAT_R16G16B16A16_SFLOAT   ? spirvOf(spv_mipgen_lanczos_rows_rgba16f_comp)
        : format == VK_FORMAT_R32G32B32A32_SFLOAT ? spirvOf(spv_mipgen_lanczos_rows_rgba32f_comp)
                                                  : spirvOf(spv_mipgen_lanczos_rows_rgba8_comp),
        2, sizeof(DownsampleParams));
}

// The vertical Lanczos shader: one for every format, as it stores without a format.
const Pipeline& MipGenerator::lanczosColumnsPipeline() {
    return pipeline("mipgen lanczos columns", spirvOf(spv_mipgen_lanczos_columns_comp), 2,
                    sizeof(DownsampleParams));
}

// One Lanczos level as two passes: rows (source -> linear RGBA32F, m_x x n_y, a transient),
// then columns (-> the level).
ImageHandle MipGenerator::recordLanczosLevel(RenderGraph& graph, ImageHandle image,
                                             const ImageDesc& desc, uint32_t level,
                                             const std::string& name) {
    const uint32_t sw = mipSize(desc.width, level - 1), sh = mipSize(desc.height, level - 1);
    const uint32_t tw = mipSize(desc.width, level), th = mipSize(desc.height, level);
    const DownsampleParams params{{int32_t(sw), int32_t(sh)},
                                  {int32_t(tw), int32_t(th)},
                                  uint32_t(MipFilter::Lanczos),
                                  isSrgbFormat(desc.format) ? 1u : 0u};
    ImageDesc rowsDesc;
    rowsDesc.kind = ImageKind::Array2D;
    rowsDesc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    rowsDesc.width = tw;
    rowsDesc.height = sh;
    rowsDesc.layers = layerCount(desc);
    rowsDesc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
    const std::string what = "mipgen lanczos " + name + " level " + std::to_string(level);
    ImageHandle rows = graph.createImage(what + " rows", rowsDesc);
    struct Data {
        ImageHandle src, dst;
    };
    // One invocation per texel of `extent`, 8x8 groups.
    auto groups = [](uint32_t w, uint32_t h) { return VkExtent2D{(w + 7) / 8, (h + 7) / 8}; };
    const Pipeline* rowsPipeline = &lanczosRowsPipeline(desc.format);
    rows = graph
               .addPass<Data>(
                   what + " rows", PassKind::Compute,
                   [&](PassBuilder& b, Data& d) {
                       d.src = b.storageRead(image, Subresource::mip(level - 1));
                       d.dst = b.storageWrite(rows);
                   },
                   [=](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                       dispatchOverViews(
                           cmd, *rowsPipeline,
                           {res.storageView(d.src, level - 1), res.storageView(d.dst, 0)}, params,
                           groups(tw, sh), rowsDesc.layers);
                   })
               .dst;
    const Pipeline* columnsPipeline = &lanczosColumnsPipeline();
    return graph
        .addPass<Data>(
            what + " columns", PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                d.src = b.storageRead(rows);
                d.dst = b.storageWrite(image, Subresource::mip(level));
            },
            [=](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                dispatchOverViews(cmd, *columnsPipeline,
                                  {res.storageView(d.src, 0), res.storageView(d.dst, level)},
                                  params, groups(tw, th), rowsDesc.layers);
            })
        .dst;
}

bool MipGenerator::takes(const ImageDesc& d) const {
    ImageDesc prepared = d;
    prepareImage(prepared);
    try {
        requireSupported(prepared, "");
        return true;
    } catch (const InputError&) {
        return false;
    }
}

void MipGenerator::requireSupported(const ImageDesc& d, const std::string& name) const {
    const std::string what = "mip generation of '" + name + "': ";
    if (d.width == 0 || d.height == 0)
        throw InputError(what + "size " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                         " is empty");
    const uint32_t limit = d.kind == ImageKind::Cube ? ctx_.features().maxImageDimensionCube
                                                     : ctx_.features().maxImageDimension2D;
    if (std::max(d.width, d.height) > limit)
        throw InputError(what + std::to_string(d.width) + "x" + std::to_string(d.height) +
                         " exceeds the device limit of " + std::to_string(limit));
    if (d.kind == ImageKind::Image3D)
        throw InputError(what + "3D images are not supported (2D, cube and 2D-array are)");
    if (!supportedFormat(d.format))
        throw InputError(what + "format " + std::to_string(int(d.format)) +
                         " is not supported (RGBA8 sRGB/UNORM, RGBA16F, RGBA32F are)");
    if (isSrgbFormat(d.format) && !d.mutableFormat)
        throw InputError(what + "an sRGB image needs mutableFormat = true (it is written "
                                "through a UNORM storage view)");
    if (d.kind == ImageKind::Cube && d.width != d.height)
        throw InputError(what + "cube faces must be square");
}

// Three levels per dispatch where the source level's sides are multiples of 8 and three levels
// remain (box filter); one level per dispatch otherwise.
bool MipGenerator::takesThreeLevels(const ImageDesc& desc, MipFilter filter, uint32_t level) {
    const uint32_t sw = mipSize(desc.width, level - 1), sh = mipSize(desc.height, level - 1);
    return filter == MipFilter::Box && !perLevelOnly_ && level + 2 < desc.mipLevels &&
           sw % 8 == 0 && sh % 8 == 0;
}

ImageHandle MipGenerator::record(RenderGraph& graph, ImageHandle image, const ImageDesc& descIn,
                                 MipFilter filter, const std::string& name) {
    ImageDesc desc = descIn;
    requireSupported(desc, name);
    if (filter == MipFilter::Lanczos && !ctx_.features().storageImageWriteWithoutFormat)
        throw InputError("mip generation of '" + name +
                         "': the Lanczos filter needs shaderStorageImageWriteWithoutFormat, "
                         "which this device lacks");
    if (desc.mipLevels == 0) desc.mipLevels = fullMipCount(desc.width, desc.height);
    desc.layers = layerCount(desc);
    for (uint32_t level = 1; level < desc.mipLevels;) {
        if (takesThreeLevels(desc, filter, level)) {
            image = recordThreeLevels(graph, image, desc, level, name);
            level += 3;
        } else if (filter == MipFilter::Lanczos) {
            image = recordLanczosLevel(graph, image, desc, level, name);
            level += 1;
        } else {
            image = recordLevel(graph, image, desc, filter, level, name);
            level += 1;
        }
    }
    return image;
}

ImageHandle MipGenerator::recordThreeLevels(RenderGraph& graph, ImageHandle image,
                                            const ImageDesc& desc, uint32_t level,
                                            const std::string& name) {
    struct Data {
        ImageHandle image;
    };
    const Pipeline* pipeline = &levels3Pipeline(desc.format);
    return graph
        .addPass<Data>(
            "mipgen box " + name + " levels " + std::to_string(level) + "-" +
                std::to_string(level + 2),
            PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                b.storageRead(image, Subresource::mip(level - 1));
                d.image = b.storageWrite(image, Subresource::mips(level, 3));
            },
            [desc, level, pipeline](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                auto view = [&](uint32_t m) { return res.storageView(d.image, m); };
                const VkExtent2D t = res.extent(d.image, level + 2);
                const Levels3Params p{{int32_t(t.width), int32_t(t.height)}};
                dispatchOverViews(cmd, *pipeline,
                                  {view(level - 1), view(level), view(level + 1), view(level + 2)},
                                  p, {(t.width + 7) / 8, t.height}, layerCount(desc)); // 8x1
            })
        .image;
}

// One box / min / max level per pass (the general shaders handle odd sizes).
ImageHandle MipGenerator::recordLevel(RenderGraph& graph, ImageHandle image, const ImageDesc& desc,
                                      MipFilter filter, uint32_t level, const std::string& name) {
    struct Data {
        ImageHandle image;
    };
    const bool srgb = isSrgbFormat(desc.format);
    const uint32_t sw = mipSize(desc.width, level - 1), sh = mipSize(desc.height, level - 1);
    const Pipeline* pipeline =
        &boxPipeline(desc.format, filter == MipFilter::Box && sw % 2 == 0 && sh % 2 == 0);
    return graph
        .addPass<Data>(
            "mipgen " + std::string(mipFilterName(filter)) + " " + name + " level " +
                std::to_string(level),
            PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                b.storageRead(image, Subresource::mip(level - 1));
                d.image = b.storageWrite(image, Subresource::mip(level));
            },
            [desc, level, filter, srgb, pipeline](const PassResources& res, const Data& d,
                                                  VkCommandBuffer cmd) {
                const VkExtent2D s = res.extent(d.image, level - 1), t = res.extent(d.image, level);
                const DownsampleParams p{{int32_t(s.width), int32_t(s.height)},
                                         {int32_t(t.width), int32_t(t.height)},
                                         uint32_t(filter),
                                         srgb ? 1u : 0u};
                dispatchOverViews(
                    cmd, *pipeline,
                    {res.storageView(d.image, level - 1), res.storageView(d.image, level)}, p,
                    {(t.width + 7) / 8, (t.height + 7) / 8}, layerCount(desc));
            })
        .image;
}

} // namespace texel
