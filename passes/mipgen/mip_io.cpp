#include "passes/mipgen/mip_io.h"

#include "engine/core/error.h"

namespace texel {

ImageHandle uploadLevel0(RenderGraph& graph, Allocator& allocator, std::deque<Buffer>& staging,
                         ImageHandle target, const ImageDesc& desc, const ImageData& level0) {
    const uint32_t layers = layerCount(desc);
    if (level0.width != desc.width || level0.height != desc.height * layers ||
        level0.pixelSize() != formatSize(desc.format))
        throw Error("uploadLevel0 '" + graph.name(target) +
                    "': data does not match the image's size or format");
    staging.emplace_back(allocator, level0.byteSize(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                         MemoryUsage::Upload, graph.name(target) + " level 0 (staging)");
    Buffer& buffer = staging.back();
    buffer.write(level0.bytes.data(), level0.byteSize());
    BufferHandle src = graph.importBuffer(buffer.name(), buffer.handle(), buffer.size());
    struct Copy {
        BufferHandle src;
        ImageHandle dst;
    };
    return graph
        .addPass<Copy>(
            "upload level 0 " + graph.name(target), PassKind::Transfer,
            [&](PassBuilder& b, Copy& d) {
                d.src = b.read(src, Access::TransferSrc);
                d.dst = b.transferDst(target, Subresource::mip(0));
            },
            [desc, layers](const PassResources& res, const Copy& d, VkCommandBuffer cmd) {
                VkBufferImageCopy region{};
                region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
                region.imageExtent = {desc.width, desc.height, 1};
                vkCmdCopyBufferToImage(cmd, res.buffer(d.src), res.image(d.dst),
                                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            })
        .dst;
}

ImageHandle recordBlitChain(RenderGraph& graph, ImageHandle image, const ImageDesc& desc) {
    const uint32_t layers = layerCount(desc);
    struct Blit {
        ImageHandle image;
    };
    for (uint32_t level = 1; level < desc.mipLevels; ++level) {
        image =
            graph
                .addPass<Blit>(
                    "blit chain " + graph.name(image) + " level " + std::to_string(level),
                    PassKind::Transfer,
                    [&](PassBuilder& b, Blit& d) {
                        b.transferSrc(image, Subresource::mip(level - 1));
                        d.image = b.transferDst(image, Subresource::mip(level));
                    },
                    [level, layers](const PassResources& res, const Blit& d, VkCommandBuffer cmd) {
                        const VkExtent2D s = res.extent(d.image, level - 1),
                                         t = res.extent(d.image, level);
                        VkImageBlit region{};
                        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, layers};
                        region.srcOffsets[1] = {int32_t(s.width), int32_t(s.height), 1};
                        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, layers};
                        region.dstOffsets[1] = {int32_t(t.width), int32_t(t.height), 1};
                        const VkImage img = res.image(d.image);
                        vkCmdBlitImage(cmd, img, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, img,
                                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                                       VK_FILTER_LINEAR);
                    })
                .image;
    }
    return image;
}

} // namespace texel
