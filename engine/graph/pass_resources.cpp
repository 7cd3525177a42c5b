#include "engine/graph/pass_resources.h"

#include "engine/core/error.h"
#include "engine/graph/render_graph.h"

#include <algorithm>

namespace texel {
namespace {

uint64_t declaredKey(ResourceKind kind, uint32_t index) {
    return uint64_t(kind == ResourceKind::Image ? 0 : 1) << 32 | index;
}

template <class Node>
void requireDeclared(const std::vector<uint64_t>& declared, uint64_t key, const std::string& pass,
                     const Node& node, const char* call) {
    if (!std::binary_search(declared.begin(), declared.end(), key))
        throw Error("render graph: pass '" + pass + "' calls " + call + "('" + node.name +
                    "') but did not declare it in its setup");
}

} // namespace

const std::string& PassResources::passName() const {
    return graph_.nodes_[pass_].name;
}

// Every accessor checks the handle and that the pass declared it: an undeclared resource has no
// barrier protecting it, which is the kind of bug that otherwise only shows as wrong pixels.
const std::vector<uint64_t>& PassResources::declared() const {
    if (declared_.empty()) {
        for (const ResourceUse& u : graph_.nodes_[pass_].uses)
            declared_.push_back(declaredKey(u.kind, u.index));
        std::sort(declared_.begin(), declared_.end());
    }
    return declared_;
}

void PassResources::check(ImageHandle h, const char* call) const {
    const auto& node = graph_.imageNode(h, call);
    requireDeclared(declared(), declaredKey(ResourceKind::Image, h.index), passName(), node, call);
}

void PassResources::check(BufferHandle h, const char* call) const {
    const auto& node = graph_.bufferNode(h, call);
    requireDeclared(declared(), declaredKey(ResourceKind::Buffer, h.index), passName(), node,
                    call);
}

VkImage PassResources::image(ImageHandle h) const {
    check(h, "image");
    return graph_.physicalImages_.at(h.index).image;
}

VkImageView PassResources::view(ImageHandle h) const {
    check(h, "view");
    return graph_.physicalImages_.at(h.index).view;
}

VkImageView PassResources::mipView(ImageHandle h, uint32_t level) const {
    check(h, "mipView");
    const auto& views = graph_.physicalImages_.at(h.index).mipViews;
    if (level >= views.size())
        throw Error("render graph: pass '" + passName() + "' asks for mip view " +
                    std::to_string(level) + " of '" + graph_.images_[h.index].name +
                    "', which has " + std::to_string(views.size()) + " mip views");
    return views[level];
}

VkImageView PassResources::arrayView(ImageHandle h) const {
    check(h, "arrayView");
    const VkImageView view = graph_.physicalImages_.at(h.index).arrayView;
    if (!view)
        throw Error("render graph: pass '" + passName() + "' asks for the 2D-array view of '" +
                    graph_.images_[h.index].name +
                    "', which has none (made for cube and array images; an import needs "
                    "ExternalImage::arrayView)");
    return view;
}

VkImageView PassResources::storageView(ImageHandle h, uint32_t level) const {
    check(h, "storageView");
    const auto& views = graph_.physicalImages_.at(h.index).storageViews;
    if (level >= views.size())
        throw Error("render graph: pass '" + passName() + "' asks for storage view " +
                    std::to_string(level) + " of '" + graph_.images_[h.index].name +
                    "', which has " + std::to_string(views.size()) +
                    " storage views (they need STORAGE usage, a 2D, cube or array image, and "
                    "mutableFormat for sRGB; an import needs ExternalImage::storageViews)");
    return views[level];
}

VkImageView PassResources::storedBytesView(ImageHandle h) const {
    check(h, "storedBytesView");
    const VkImageView view = graph_.physicalImages_.at(h.index).storedBytesView;
    if (!view)
        throw Error("render graph: pass '" + passName() + "' asks for the stored-bytes view of '" +
                    graph_.images_[h.index].name +
                    "', which has none (made for a mutable-format sRGB image with SAMPLED usage; "
                    "an import needs ExternalImage::storedBytesView)");
    return view;
}

const ImageDesc& PassResources::desc(ImageHandle h) const {
    check(h, "desc");
    return graph_.images_[h.index].desc;
}

VkExtent2D PassResources::extent(ImageHandle h, uint32_t mip) const {
    check(h, "extent");
    const ImageDesc& d = graph_.images_[h.index].desc;
    return mipExtent2D(d, mip);
}

VkBuffer PassResources::buffer(BufferHandle h) const {
    check(h, "buffer");
    return graph_.physicalBuffers_.at(h.index).buffer;
}

VkDeviceSize PassResources::size(BufferHandle h) const {
    check(h, "size");
    return graph_.buffers_[h.index].desc.size;
}

} // namespace texel
