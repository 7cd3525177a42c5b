#include "engine/graph/render_graph.h"

#include "engine/core/error.h"
#include "engine/graph/transient_cache.h"

#include <atomic>

namespace texel {
namespace {

// Serial 0 is "no graph", so default handles never match a real graph.
std::atomic<uint32_t> nextSerial{1};

} // namespace

RenderGraph::RenderGraph() : serial_(nextSerial.fetch_add(1)) {}
RenderGraph::~RenderGraph() = default;

ImageHandle RenderGraph::createImage(const std::string& name, const ImageDesc& desc) {
    if (desc.width == 0 || desc.height == 0)
        throw Error("render graph: transient image '" + name + "' has an empty size");
    invalidate();
    ImageNode node;
    node.name = name;
    node.desc = resolvedDesc(desc);
    node.versions.producer.push_back(Lifetime::NONE); // v0: nobody wrote it
    images_.push_back(std::move(node));
    return {uint32_t(images_.size() - 1), 0, serial_};
}

ImageHandle RenderGraph::importImage(const std::string& name, const ExternalImage& image,
                                     ImageState initial) {
    if (image.image == VK_NULL_HANDLE)
        throw Error("render graph: imported image '" + name + "' has no VkImage");
    if (image.desc.mipLevels == 0)
        throw Error("render graph: imported image '" + name +
                    "' must state its real mip count (desc.mipLevels is 0)");
    invalidate();
    ImageNode node;
    node.name = name;
    node.desc = resolvedDesc(image.desc);
    node.imported = true;
    node.external = image;
    node.initial = initial;
    node.versions.producer.push_back(Lifetime::NONE);
    images_.push_back(std::move(node));
    return {uint32_t(images_.size() - 1), 0, serial_};
}

BufferHandle RenderGraph::createBuffer(const std::string& name, const BufferDesc& desc) {
    if (desc.size == 0) throw Error("render graph: transient buffer '" + name + "' has size 0");
    invalidate();
    BufferNode node;
    node.name = name;
    node.desc = desc;
    node.versions.producer.push_back(Lifetime::NONE);
    buffers_.push_back(std::move(node));
    return {uint32_t(buffers_.size() - 1), 0, serial_};
}

BufferHandle RenderGraph::importBuffer(const std::string& name, VkBuffer buffer, VkDeviceSize size,
                                       BufferState initial) {
    if (buffer == VK_NULL_HANDLE)
        throw Error("render graph: imported buffer '" + name + "' has no VkBuffer");
    invalidate();
    BufferNode node;
    node.name = name;
    node.desc = {size, 0};
    node.imported = true;
    node.external = buffer;
    node.initial = initial;
    node.versions.producer.push_back(Lifetime::NONE);
    buffers_.push_back(std::move(node));
    return {uint32_t(buffers_.size() - 1), 0, serial_};
}

void RenderGraph::exportImage(ImageHandle image, Access finalAccess) {
    const ImageNode& node = imageNode(image, "exportImage");
    if (!accessInfo(finalAccess).images)
        throw Error("render graph: exportImage('" + node.name + "', " + accessName(finalAccess) +
                    "): that access is for buffers");
    invalidate();
    Versions& v = images_[image.index].versions;
    v.exported = true;
    v.finalAccess = finalAccess;
}

void RenderGraph::exportBuffer(BufferHandle buffer, Access finalAccess) {
    const BufferNode& node = bufferNode(buffer, "exportBuffer");
    if (!accessInfo(finalAccess).buffers)
        throw Error("render graph: exportBuffer('" + node.name + "', " + accessName(finalAccess) +
                    "): that access is for images");
    invalidate();
    Versions& v = buffers_[buffer.index].versions;
    v.exported = true;
    v.finalAccess = finalAccess;
}

uint32_t RenderGraph::beginPass(const std::string& name, PassKind kind) {
    invalidate();
    PassNode node;
    node.name = name;
    node.kind = kind;
    nodes_.push_back(std::move(node));
    return uint32_t(nodes_.size() - 1);
}

void RenderGraph::endPass(uint32_t pass, std::unique_ptr<PassDataBase> data, ExecuteFn execute) {
    PassNode& node = nodes_[pass];
    node.data = std::move(data);
    node.execute = std::move(execute);
    // The pass's writes become the current versions only now, so that every declaration inside
    // one setup is checked against the versions the pass started with.
    for (const ResourceUse& use : node.uses) {
        if (!use.write) continue;
        if (use.kind == ResourceKind::Image && use.index < images_.size() && use.graph == serial_)
            images_[use.index].versions.current =
                std::max(images_[use.index].versions.current, use.newVersion);
        if (use.kind == ResourceKind::Buffer && use.index < buffers_.size() && use.graph == serial_)
            buffers_[use.index].versions.current =
                std::max(buffers_[use.index].versions.current, use.newVersion);
    }
}

const RenderGraph::ImageNode& RenderGraph::imageNode(ImageHandle h, const char* what) const {
    if (!h.valid()) throw Error(std::string("render graph: ") + what + ": invalid image handle");
    if (h.graph != serial_)
        throw Error(std::string("render graph: ") + what +
                    ": image handle belongs to another RenderGraph");
    if (h.index >= images_.size())
        throw Error(std::string("render graph: ") + what + ": image handle index " +
                    std::to_string(h.index) + " is out of range (" +
                    std::to_string(images_.size()) + " images)");
    return images_[h.index];
}

const RenderGraph::BufferNode& RenderGraph::bufferNode(BufferHandle h, const char* what) const {
    if (!h.valid()) throw Error(std::string("render graph: ") + what + ": invalid buffer handle");
    if (h.graph != serial_)
        throw Error(std::string("render graph: ") + what +
                    ": buffer handle belongs to another RenderGraph");
    if (h.index >= buffers_.size())
        throw Error(std::string("render graph: ") + what + ": buffer handle index " +
                    std::to_string(h.index) + " is out of range (" +
                    std::to_string(buffers_.size()) + " buffers)");
    return buffers_[h.index];
}

void RenderGraph::requireCompiled(const char* what) const {
    if (!compiled_) throw Error(std::string("render graph: ") + what + " needs compile() first");
}

const std::vector<CompiledPass>& RenderGraph::passes() const {
    requireCompiled("passes()");
    return passes_;
}

const std::vector<std::string>& RenderGraph::culledPasses() const {
    requireCompiled("culledPasses()");
    return culled_;
}

const std::vector<BarrierRecord>& RenderGraph::barriersBefore(uint32_t passIndex) const {
    requireCompiled("barriersBefore()");
    if (passIndex >= passes_.size())
        throw Error("render graph: barriersBefore(" + std::to_string(passIndex) + "): only " +
                    std::to_string(passes_.size()) + " passes survived culling");
    return passes_[passIndex].barriers;
}

const std::vector<BarrierRecord>& RenderGraph::finalBarriers() const {
    requireCompiled("finalBarriers()");
    return finalBarriers_;
}

Lifetime RenderGraph::lifetime(ImageHandle image) const {
    requireCompiled("lifetime()");
    return imageNode(image, "lifetime").versions.life;
}

Lifetime RenderGraph::lifetime(BufferHandle buffer) const {
    requireCompiled("lifetime()");
    return bufferNode(buffer, "lifetime").versions.life;
}

VkImageUsageFlags RenderGraph::imageUsage(ImageHandle image) const {
    requireCompiled("imageUsage()");
    return imageNode(image, "imageUsage").usage;
}

VkBufferUsageFlags RenderGraph::bufferUsage(BufferHandle buffer) const {
    requireCompiled("bufferUsage()");
    return bufferNode(buffer, "bufferUsage").usage;
}

const ImageDesc& RenderGraph::imageDesc(ImageHandle image) const {
    return imageNode(image, "imageDesc").desc;
}

const std::string& RenderGraph::name(ImageHandle image) const {
    return imageNode(image, "name").name;
}

const std::string& RenderGraph::name(BufferHandle buffer) const {
    return bufferNode(buffer, "name").name;
}

void RenderGraph::useTransientCache(std::shared_ptr<TransientCache> cache) {
    cache_ = std::move(cache);
}

} // namespace texel
