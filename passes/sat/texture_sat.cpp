#include "passes/sat/texture_sat.h"

#include "engine/core/error.h"

namespace texel {

void TextureSat::record(RenderGraph& graph, ImageHandle texture, const Image& image,
                        BufferHandle table, BufferHandle mean) {
    const std::string name = image.name();
    auto canBlit = [&](VkFormat f, VkFormatFeatureFlags feature) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(ctx_.physicalDevice(), f, &props);
        return (props.optimalTilingFeatures & feature) != 0;
    };
    if (!canBlit(image.desc().format, VK_FORMAT_FEATURE_BLIT_SRC_BIT) ||
        !canBlit(VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_FEATURE_BLIT_DST_BIT))
        throw InputError("material.filter 'sat': this device cannot blit texture '" + name +
                         "' into RGBA32F (needed to build its table from linear values)");
    ImageDesc linearDesc{ImageKind::Image2D, VK_FORMAT_R32G32B32A32_SFLOAT, image.desc().width,
                         image.desc().height};
    linearDesc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    ImageHandle linear = graph.createImage(name + " linear", linearDesc);
    struct Blit {
        ImageHandle src, dst;
    };
    const VkExtent2D size{image.desc().width, image.desc().height};
    linear = graph
                 .addPass<Blit>(
                     "sat linearize " + name, PassKind::Transfer,
                     [&](PassBuilder& b, Blit& d) {
                         d.src = b.transferSrc(texture, Subresource::mip(0));
                         d.dst = b.transferDst(linear);
                     },
                     [size](const PassResources& res, const Blit& d, VkCommandBuffer cmd) {
                         VkImageBlit2 region{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
                         region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                         region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                         region.srcOffsets[1] =
                             region.dstOffsets[1] = {int32_t(size.width), int32_t(size.height), 1};
                         VkBlitImageInfo2 info{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
                         info.srcImage = res.image(d.src);
                         info.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
                         info.dstImage = res.image(d.dst);
                         info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
                         info.regionCount = 1;
                         info.pRegions = &region;
                         info.filter = VK_FILTER_NEAREST;
                         vkCmdBlitImage2(cmd, &info);
                     })
                 .dst;
    const SatGenerator::Result out =
        generator_.record(graph, linear, graph.imageDesc(linear), table, mean, name);
    graph.exportBuffer(out.table, Access::StorageBufferReadGraphics);
    graph.exportBuffer(out.mean, Access::StorageBufferReadGraphics);
}

} // namespace texel
