#include "engine/render/upload.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cstring>

namespace texel {

VkFormat vkFormatFor(const ImageData& img) {
    const bool srgb = img.colorSpace == ColorSpace::SRGB;
    switch (img.type) {
    case PixelType::U8:
        if (img.channels == 4) return srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
        if (img.channels == 1) return srgb ? VK_FORMAT_R8_SRGB : VK_FORMAT_R8_UNORM;
        if (img.channels == 2) return VK_FORMAT_R8G8_UNORM;
        break;
    case PixelType::F16:
        if (img.channels == 4) return VK_FORMAT_R16G16B16A16_SFLOAT;
        if (img.channels == 1) return VK_FORMAT_R16_SFLOAT;
        if (img.channels == 2) return VK_FORMAT_R16G16_SFLOAT;
        break;
    case PixelType::F32:
        if (img.channels == 4) return VK_FORMAT_R32G32B32A32_SFLOAT;
        if (img.channels == 1) return VK_FORMAT_R32_SFLOAT;
        if (img.channels == 2) return VK_FORMAT_R32G32_SFLOAT;
        break;
    }
    throw Error("no Vulkan format for a " + std::to_string(img.channels) +
                "-channel image (convert to 1, 2 or 4 channels)");
}

namespace {

// The ImageData shape that a texel of `format` reads back into.
ImageData shapeOf(VkFormat format, uint32_t w, uint32_t h) {
    auto make = [&](uint32_t c, PixelType t, ColorSpace cs) {
        return ImageData{w, h, c, t, cs, {}};
    };
    switch (format) {
    case VK_FORMAT_R8G8B8A8_SRGB:
        return make(4, PixelType::U8, ColorSpace::SRGB);
    case VK_FORMAT_B8G8R8A8_SRGB:
        return make(4, PixelType::U8, ColorSpace::SRGB); // caller swaps R, B
    case VK_FORMAT_R8G8B8A8_UNORM:
        return make(4, PixelType::U8, ColorSpace::Linear);
    case VK_FORMAT_R8_UNORM:
        return make(1, PixelType::U8, ColorSpace::Linear);
    case VK_FORMAT_R8_SRGB:
        return make(1, PixelType::U8, ColorSpace::SRGB);
    case VK_FORMAT_R8G8_UNORM:
        return make(2, PixelType::U8, ColorSpace::Linear);
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return make(4, PixelType::F16, ColorSpace::Linear);
    case VK_FORMAT_R16G16_SFLOAT:
        return make(2, PixelType::F16, ColorSpace::Linear);
    case VK_FORMAT_R16_SFLOAT:
        return make(1, PixelType::F16, ColorSpace::Linear);
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        return make(4, PixelType::F32, ColorSpace::Linear);
    case VK_FORMAT_R32G32_SFLOAT:
        return make(2, PixelType::F32, ColorSpace::Linear);
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
        return make(1, PixelType::F32, ColorSpace::Linear);
    default:
        throw Error("readback: format " + std::to_string(int(format)) + " is not supported");
    }
}

} // namespace

Buffer& Uploader::stage(const void* data, VkDeviceSize bytes, const std::string& name) {
    staging_.emplace_back(allocator_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload,
                          name + " (staging)");
    staging_.back().write(data, bytes);
    return staging_.back();
}

BufferHandle Uploader::uploadBuffer(RenderGraph& graph, Buffer& target, const void* data,
                                    VkDeviceSize bytes, Access finalAccess) {
    Buffer& staging = stage(data, bytes, target.name());
    struct Data {
        BufferHandle src, dst;
    };
    BufferHandle src = graph.importBuffer(staging.name(), staging.handle(), bytes);
    BufferHandle dst = graph.importBuffer(target.name(), target.handle(), target.size());
    const Data& d = graph.addPass<Data>(
        "upload " + target.name(), PassKind::Transfer,
        [&](PassBuilder& b, Data& data) {
            data.src = b.read(src, Access::TransferSrc);
            data.dst = b.write(dst, Access::TransferDst);
        },
        [bytes](const PassResources& res, const Data& data, VkCommandBuffer cmd) {
            VkBufferCopy region{0, 0, bytes};
            vkCmdCopyBuffer(cmd, res.buffer(data.src), res.buffer(data.dst), 1, &region);
        });
    graph.exportBuffer(d.dst, finalAccess);
    return d.dst;
}

ImageHandle Uploader::uploadImage(RenderGraph& graph, Image& target, const ImageData& level0,
                                  const MipChainRecorder& mips) {
    const ImageDesc& desc = target.desc();
    const VkDeviceSize bytes = level0.byteSize();
    // Layers (cube faces) are stacked vertically in level0: height = image height * layers.
    if (level0.width != desc.width || level0.height != desc.height * desc.layers * desc.depth ||
        level0.pixelSize() != formatSize(desc.format))
        throw Error("upload '" + target.name() +
                    "': data does not match the image's size or format");
    Buffer& staging = stage(level0.bytes.data(), bytes, target.name());

    struct Copy {
        BufferHandle src;
        ImageHandle dst;
    };
    BufferHandle src = graph.importBuffer(staging.name(), staging.handle(), bytes);
    ImageHandle image = graph.importImage(target.name(), external(target));
    const Copy& copy = graph.addPass<Copy>(
        "upload " + target.name(), PassKind::Transfer,
        [&](PassBuilder& b, Copy& data) {
            data.src = b.read(src, Access::TransferSrc);
            data.dst = b.write(image, Access::TransferDst, Subresource{0, 1});
        },
        [desc](const PassResources& res, const Copy& data, VkCommandBuffer cmd) {
            VkBufferImageCopy region{};
            region.imageSubresource = {aspectOf(desc.format), 0, 0, desc.layers};
            region.imageExtent = {desc.width, desc.height, desc.depth};
            vkCmdCopyBufferToImage(cmd, res.buffer(data.src), res.image(data.dst),
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
    image = copy.dst;
    if (desc.mipLevels > 1 && mips) {
        image = mips.record(graph, image, desc, target.name());
        graph.exportImage(image, Access::SampledFragment);
        return image;
    }

    // Mip chain by blits: read level i, write level i+1 (per-mip handles, no hand barriers).
    for (uint32_t level = 1; level < desc.mipLevels; ++level) {
        struct Blit {
            ImageHandle image;
        };
        const Blit& blit = graph.addPass<Blit>(
            "mip " + std::to_string(level) + " " + target.name(), PassKind::Transfer,
            [&](PassBuilder& b, Blit& data) {
                b.read(image, Access::TransferSrc, Subresource{level - 1, 1});
                data.image = b.write(image, Access::TransferDst, Subresource{level, 1});
            },
            [desc, level, &target](const PassResources& res, const Blit& data,
                                   VkCommandBuffer cmd) {
                VkExtent3D s = target.extent(level - 1), d = target.extent(level);
                VkImageBlit region{};
                region.srcSubresource = {aspectOf(desc.format), level - 1, 0, desc.layers};
                region.srcOffsets[1] = {int32_t(s.width), int32_t(s.height), int32_t(s.depth)};
                region.dstSubresource = {aspectOf(desc.format), level, 0, desc.layers};
                region.dstOffsets[1] = {int32_t(d.width), int32_t(d.height), int32_t(d.depth)};
                VkImage img = res.image(data.image);
                vkCmdBlitImage(cmd, img, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, img,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_LINEAR);
            });
        image = blit.image;
    }
    graph.exportImage(image, Access::SampledFragment);
    return image;
}

Readback::Readback(Allocator& allocator, RenderGraph& graph, ImageHandle image,
                   const ImageDesc& desc, const std::string& name, uint32_t level, uint32_t layer) {
    const uint32_t w = mipSize(desc.width, level), h = mipSize(desc.height, level);
    // A 3D image reads back whole at `level`, its slices stacked: row y of slice z is row
    // z * h + y of the result.
    const uint32_t slices = desc.kind == ImageKind::Image3D ? mipSize(desc.depth, level) : 1;
    layout_ = shapeOf(desc.format, w, h * slices);
    const VkDeviceSize bytes = layout_.byteSize();
    buffer_ = Buffer(allocator, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                     name + " (readback)");
    struct Data {
        ImageHandle src;
        BufferHandle dst;
    };
    BufferHandle dst = graph.importBuffer(buffer_.name(), buffer_.handle(), bytes);
    const Data& d = graph.addPass<Data>(
        "readback " + name, PassKind::Transfer,
        [&](PassBuilder& b, Data& data) {
            data.src = b.read(image, Access::TransferSrc, Subresource{level, 1, layer, 1});
            data.dst = b.write(dst, Access::TransferDst);
        },
        [=](const PassResources& res, const Data& data, VkCommandBuffer cmd) {
            VkBufferImageCopy region{};
            region.imageSubresource = {aspectOf(desc.format), level, layer, 1};
            region.imageExtent = {w, h, slices};
            vkCmdCopyImageToBuffer(cmd, res.image(data.src), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   res.buffer(data.dst), 1, &region);
        });
    graph.exportBuffer(d.dst, Access::HostRead);
}

ImageData Readback::result() const {
    buffer_.invalidate();
    ImageData out = layout_;
    out.bytes.resize(out.byteSize());
    std::memcpy(out.bytes.data(), buffer_.mapped(), out.bytes.size());
    return out;
}

} // namespace texel
