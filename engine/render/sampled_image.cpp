#include "engine/render/sampled_image.h"

namespace texel {

ImageHandle uploadSampledImage(Allocator& allocator, Uploader& uploader, RenderGraph& graph,
                               const MipChainRecorder& mips, const ImageData& data,
                               const std::string& name, std::unique_ptr<Image>& out) {
    ImageDesc desc;
    desc.format = vkFormatFor(data);
    desc.width = data.width;
    desc.height = data.height;
    desc.mipLevels = 0; // full chain
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    // Decided once: the image is made for the chain that fills it.
    const bool computeChain = mips && mips.takes(desc);
    if (computeChain) mips.prepare(desc);
    out = std::make_unique<Image>(allocator, desc, name);
    return uploader.uploadImage(graph, *out, data, computeChain ? mips : MipChainRecorder{});
}

} // namespace texel
