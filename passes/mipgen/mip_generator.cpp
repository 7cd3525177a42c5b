#include "passes/mipgen/mip_generator.h"

#include "engine/core/error.h"
#include "engine/vk/check.h"
#include "passes/mipgen/compute_spirv.h"
#include "passes/mipgen/storage_views.h"
#include "shaders/mipgen/downsample.comp.h"
#include "shaders/mipgen/downsample_lanczos.comp.h"

#include <memory>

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

uint32_t layerCount(const ImageDesc& d) {
    return d.kind == ImageKind::Cube ? 6 : d.layers;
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

MipGenerator::MipGenerator(Context& ctx) : ctx_(ctx) {
    auto make = [&](const char* name, std::span<const uint32_t> spirv) {
        ComputePipelineDesc d;
        d.name = name;
        const std::vector<uint32_t> code = withLiteralLocalSize(spirv);
        d.shader = {code, VK_SHADER_STAGE_COMPUTE_BIT};
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                      {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
        d.pushConstantBytes = sizeof(DownsampleParams);
        return createComputePipeline(ctx, d);
    };
    downsample_ = make("mipgen downsample", spirvOf(spv_mipgen_downsample_comp));
    lanczos_ = make("mipgen downsample lanczos", spirvOf(spv_mipgen_downsample_lanczos_comp));
    VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO}; // texelFetch ignores its state
    s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    TEXEL_VK(vkCreateSampler(ctx.device(), &s, nullptr, &sampler_));
}

MipGenerator::~MipGenerator() {
    vkDestroySampler(ctx_.device(), sampler_, nullptr);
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

ImageHandle MipGenerator::record(RenderGraph& graph, ImageHandle image, const ImageDesc& descIn,
                                 MipFilter filter, const std::string& name) {
    ImageDesc desc = descIn;
    requireSupported(desc, name);
    if (desc.mipLevels == 0) desc.mipLevels = fullMipCount(desc.width, desc.height);
    if (desc.kind == ImageKind::Cube) desc.layers = 6;
    if (desc.mipLevels == 1) return image;

    auto views = std::make_shared<StorageViews>(ctx_.device());
    const bool srgb = isSrgbFormat(desc.format);
    struct Data {
        ImageHandle image;
    };
    for (uint32_t level = 1; level < desc.mipLevels; ++level) {
        image =
            graph
                .addPass<Data>(
                    "mipgen " + std::string(mipFilterName(filter)) + " " + name + " level " +
                        std::to_string(level),
                    PassKind::Compute,
                    [&](PassBuilder& b, Data& d) {
                        b.sample(image, VK_SHADER_STAGE_COMPUTE_BIT, Subresource::mip(level - 1));
                        d.image = b.storageWrite(image, Subresource::mip(level));
                    },
                    [this, views, desc, level, filter, srgb](const PassResources& res,
                                                             const Data& d, VkCommandBuffer cmd) {
                        const VkImage img = res.image(d.image);
                        const VkDescriptorImageInfo src{
                            sampler_, views->level(res.context(), img, desc, level - 1),
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                        const VkDescriptorImageInfo dst{
                            VK_NULL_HANDLE, views->level(res.context(), img, desc, level),
                            VK_IMAGE_LAYOUT_GENERAL};
                        const VkWriteDescriptorSet writes[] = {
                            imageWrite(0, &src),
                            imageWrite(1, &dst, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                        const VkExtent2D s = res.extent(d.image, level - 1),
                                         t = res.extent(d.image, level);
                        const DownsampleParams p{{int32_t(s.width), int32_t(s.height)},
                                                 {int32_t(t.width), int32_t(t.height)},
                                                 uint32_t(filter),
                                                 srgb ? 1u : 0u};
                        const Pipeline& pipeline =
                            filter == MipFilter::Lanczos ? lanczos_ : downsample_;
                        pipeline.bind(cmd);
                        pipeline.push(cmd, writes);
                        pipeline.pushConstants(cmd, p);
                        vkCmdDispatch(cmd, (t.width + 7) / 8, (t.height + 7) / 8, layerCount(desc));
                    })
                .image;
    }
    return image;
}

} // namespace texel
