#pragma once
// PassResources: what a pass's execute lambda gets to turn handles into Vulkan objects.
// Only resources the pass declared in its setup may be asked for; anything else is an Error
// naming the pass and the resource, so an undeclared (hence unsynchronized) use cannot hide.
#include "engine/graph/handles.h"
#include "engine/resources/image.h"

#include <cstdint>
#include <string>
#include <vector>

namespace texel {

class RenderGraph;

class PassResources {
  public:
    VkImage image(ImageHandle h) const;
    VkImageView view(ImageHandle h) const;
    VkImageView mipView(ImageHandle h, uint32_t level) const;
    // Image::arrayView: a cube's faces (or an array's layers) as a 2D array, every mip.
    VkImageView arrayView(ImageHandle h) const;
    // Image::storageView of a transient (made with the image, which has STORAGE usage when a
    // pass declares a storage access) or of an import whose ExternalImage carries it.
    VkImageView storageView(ImageHandle h, uint32_t level) const;
    // Image::storedBytesView: mip 0 of an sRGB image sampled as UNORM (its stored bytes).
    VkImageView storedBytesView(ImageHandle h) const;
    const ImageDesc& desc(ImageHandle h) const;
    VkExtent2D extent(ImageHandle h, uint32_t mip = 0) const;
    VkBuffer buffer(BufferHandle h) const;
    VkDeviceSize size(BufferHandle h) const;
    Context& context() const { return context_; }
    const std::string& passName() const;

  private:
    friend class RenderGraph;
    PassResources(const RenderGraph& graph, Context& context, uint32_t declIndex)
        : graph_(graph), context_(context), pass_(declIndex) {}

    void check(ImageHandle h, const char* call) const;
    void check(BufferHandle h, const char* call) const;
    const std::vector<uint64_t>& declared() const;

    const RenderGraph& graph_;
    Context& context_;
    uint32_t pass_; // declaration index
    // The pass's declared (kind, index) keys, sorted, made on the first check: a pass drawing
    // thousands of meshes asks for thousands of handles, and a scan of its uses for each one
    // made recording quadratic in the draw count.
    mutable std::vector<uint64_t> declared_;
};

} // namespace texel
