#include "engine/graph/builder.h"

#include "engine/core/error.h"
#include "engine/graph/render_graph.h"

namespace texel {
namespace {

bool coversWhole(const Subresource& r, const ImageDesc& d) {
    const bool allMips =
        r.baseMip == 0 && (r.mipCount == Subresource::ALL || r.mipCount >= d.mipLevels);
    const bool allLayers =
        r.baseLayer == 0 && (r.layerCount == Subresource::ALL || r.layerCount >= d.layers);
    return allMips && allLayers;
}

// One mip of one layer, or of all layers (layered rendering).
Subresource attachmentRange(uint32_t mip, uint32_t layer) {
    if (layer == PassBuilder::allLayers) return {mip, 1, 0, Subresource::ALL};
    return {mip, 1, layer, 1};
}

} // namespace

// Declarations are recorded as given; compile()'s validate stage reports bad handles with the
// pass and resource named. Here we only avoid indexing out of range.
ImageHandle PassBuilder::declare(ImageHandle image, Access access, Subresource range, bool write,
                                 std::optional<AttachmentLoad> attachment) {
    ResourceUse use;
    use.kind = ResourceKind::Image;
    use.index = image.index;
    use.graph = image.graph;
    use.version = image.version;
    use.newVersion = image.version;
    use.access = access;
    use.range = range;
    use.write = write;
    use.attachment = attachment;
    const bool known = image.graph == graph_.serial_ && image.index < graph_.images_.size();
    if (write) {
        use.newVersion =
            known ? graph_.images_[image.index].versions.current + 1 : image.version + 1;
        // The previous version still matters unless this write replaces all of it: a partial
        // (per-mip) write keeps the other levels, a Load or read-modify-write keeps the texels.
        const bool replaces = accessInfo(access).access == writeBits(accessInfo(access).access) ||
                              (attachment && attachment->op != AttachmentLoad::Op::Load);
        const bool loads = attachment && attachment->op == AttachmentLoad::Op::Load;
        use.keepsPrevious =
            loads || !replaces || !known || !coversWhole(range, graph_.images_[image.index].desc);
    }
    graph_.nodes_[pass_].uses.push_back(use);
    return {image.index, use.newVersion, image.graph};
}

ImageHandle PassBuilder::read(ImageHandle image, Access access, Subresource range) {
    return declare(image, access, range, false, std::nullopt);
}

ImageHandle PassBuilder::write(ImageHandle image, Access access, Subresource range) {
    std::optional<AttachmentLoad> attachment;
    // A color/depth write declared without a load op keeps the old contents (LOAD).
    if (access == Access::ColorAttachment || access == Access::DepthAttachment)
        attachment = AttachmentLoad::load();
    return declare(image, access, range, true, attachment);
}

BufferHandle PassBuilder::read(BufferHandle buffer, Access access) {
    ResourceUse use;
    use.kind = ResourceKind::Buffer;
    use.index = buffer.index;
    use.graph = buffer.graph;
    use.version = use.newVersion = buffer.version;
    use.access = access;
    graph_.nodes_[pass_].uses.push_back(use);
    return buffer;
}

BufferHandle PassBuilder::write(BufferHandle buffer, Access access) {
    ResourceUse use;
    use.kind = ResourceKind::Buffer;
    use.index = buffer.index;
    use.graph = buffer.graph;
    use.version = buffer.version;
    const bool known = buffer.graph == graph_.serial_ && buffer.index < graph_.buffers_.size();
    use.newVersion =
        known ? graph_.buffers_[buffer.index].versions.current + 1 : buffer.version + 1;
    use.access = access;
    use.write = true;
    // Buffers have no sub-ranges here, so a pure write is taken to replace the contents.
    use.keepsPrevious = accessInfo(access).access != writeBits(accessInfo(access).access);
    graph_.nodes_[pass_].uses.push_back(use);
    return {buffer.index, use.newVersion, buffer.graph};
}

ImageHandle PassBuilder::sample(ImageHandle image, VkShaderStageFlagBits stage, Subresource range) {
    switch (stage) {
    case VK_SHADER_STAGE_FRAGMENT_BIT:
        return read(image, Access::SampledFragment, range);
    case VK_SHADER_STAGE_VERTEX_BIT:
        return read(image, Access::SampledVertex, range);
    case VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT:
        return read(image, Access::SampledTessellationControl, range);
    case VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT:
        return read(image, Access::SampledTessellationEvaluation, range);
    case VK_SHADER_STAGE_GEOMETRY_BIT:
        return read(image, Access::SampledGeometry, range);
    case VK_SHADER_STAGE_COMPUTE_BIT:
        return read(image, Access::SampledCompute, range);
    default:
        throw Error("render graph: pass '" + passName() +
                    "': sample() takes one shader stage: vertex, tessellation control or "
                    "evaluation, geometry, fragment or compute");
    }
}

ImageHandle PassBuilder::storageRead(ImageHandle image, Subresource range) {
    return read(image, Access::StorageReadCompute, range);
}

ImageHandle PassBuilder::storageRead(ImageHandle image, VkShaderStageFlagBits stage,
                                     Subresource range) {
    if (stage == VK_SHADER_STAGE_COMPUTE_BIT) return read(image, Access::StorageReadCompute, range);
    if ((stage & VK_SHADER_STAGE_ALL_GRAPHICS) == 0 || (stage & (stage - 1)) != 0)
        throw Error("render graph: pass '" + passName() +
                    "': storageRead() takes one shader stage (compute or a graphics stage)");
    return read(image, Access::StorageReadGraphics, range);
}

ImageHandle PassBuilder::storageWrite(ImageHandle image, Subresource range) {
    return write(image, Access::StorageWriteCompute, range);
}

ImageHandle PassBuilder::storageReadWrite(ImageHandle image, Subresource range) {
    return write(image, Access::StorageReadWriteCompute, range);
}

ImageHandle PassBuilder::transferSrc(ImageHandle image, Subresource range) {
    return read(image, Access::TransferSrc, range);
}

ImageHandle PassBuilder::transferDst(ImageHandle image, Subresource range) {
    return write(image, Access::TransferDst, range);
}

ImageHandle PassBuilder::colorAttachment(ImageHandle image, AttachmentLoad load, uint32_t mip,
                                         uint32_t layer) {
    return declare(image, Access::ColorAttachment, attachmentRange(mip, layer), true, load);
}

ImageHandle PassBuilder::depthAttachment(ImageHandle image, AttachmentLoad load, uint32_t layer) {
    return declare(image, Access::DepthAttachment, attachmentRange(0, layer), true, load);
}

ImageHandle PassBuilder::depthRead(ImageHandle image, uint32_t layer) {
    return declare(image, Access::DepthRead, attachmentRange(0, layer), false,
                   AttachmentLoad::load());
}

void PassBuilder::frontFace(VkFrontFace face) {
    graph_.nodes_[pass_].frontFace = face;
}

void PassBuilder::scissor(VkRect2D rect) {
    graph_.nodes_[pass_].scissor = rect;
}

void PassBuilder::sideEffect() {
    graph_.nodes_[pass_].sideEffect = true;
}

const std::string& PassBuilder::passName() const {
    return graph_.nodes_[pass_].name;
}

} // namespace texel
