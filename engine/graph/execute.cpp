// execute() / run(): physical transients, then per kept pass: label, timestamps, one
// vkCmdPipelineBarrier2, dynamic rendering for graphics passes, the pass's own commands.
#include "engine/graph/render_graph.h"
#include "engine/graph/rendering_merge.h"

#include "engine/core/error.h"
#include "engine/graph/transient_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace texel {
namespace {

VkImageAspectFlags barrierAspect(VkFormat format) {
    // A combined depth/stencil image changes layout for both aspects at once.
    if (format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D32_SFLOAT_S8_UINT ||
        format == VK_FORMAT_D16_UNORM_S8_UINT)
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    return aspectOf(format);
}

VkAttachmentLoadOp loadOp(const AttachmentLoad& load) {
    switch (load.op) {
    case AttachmentLoad::Op::Clear:
        return VK_ATTACHMENT_LOAD_OP_CLEAR;
    case AttachmentLoad::Op::Load:
        return VK_ATTACHMENT_LOAD_OP_LOAD;
    case AttachmentLoad::Op::DontCare:
        return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    return VK_ATTACHMENT_LOAD_OP_LOAD;
}

// Image views need at least one view-capable usage; an image only ever copied or blitted has
// none, yet texel::Image always creates views. SAMPLED is the cheapest such usage to add.
constexpr VkImageUsageFlags kViewUsages =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;

// A declared attachment covering every layer renders layered; anything else is one layer
// (validate() allows nothing in between).
bool allLayers(const Subresource& r, const ImageDesc& d) {
    return r.layerCount == Subresource::ALL || (r.baseLayer == 0 && r.layerCount == d.layers);
}

bool sameSubresource(const ResourceUse& a, const ResourceUse& b) {
    return a.kind == b.kind && a.index == b.index && a.access == b.access &&
           a.range.baseMip == b.range.baseMip && a.range.mipCount == b.range.mipCount &&
           a.range.baseLayer == b.range.baseLayer && a.range.layerCount == b.range.layerCount;
}

} // namespace

bool drawsInRenderingOf(const CompiledPass& pass, const CompiledPass& next) {
    if (pass.kind != PassKind::Graphics || next.kind != PassKind::Graphics) return false;
    std::vector<const ResourceUse*> a, b;
    for (const ResourceUse& u : pass.uses)
        if (u.attachment) a.push_back(&u);
    for (const ResourceUse& u : next.uses)
        if (u.attachment) b.push_back(&u);
    if (a.empty() || a.size() != b.size()) return false;
    for (const ResourceUse* u : b) {
        if (u->attachment->op != AttachmentLoad::Op::Load) return false;
        if (std::none_of(a.begin(), a.end(),
                         [&](const ResourceUse* v) { return sameSubresource(*u, *v); }))
            return false;
    }
    for (const BarrierRecord& r : next.barriers) {
        const bool onAttachment =
            r.kind == ResourceKind::Image && std::any_of(b.begin(), b.end(), [&](auto* u) {
                return u->index == r.index;
            });
        if (!onAttachment || r.oldLayout != r.newLayout) return false;
    }
    return true;
}

void RenderGraph::createTransients(Allocator& allocator) {
    if (!cache_) cache_ = std::make_shared<TransientCache>();
    cache_->beginFrame();
    physicalImages_.assign(images_.size(), {});
    physicalBuffers_.assign(buffers_.size(), {});
    for (size_t i = 0; i < images_.size(); ++i) {
        const ImageNode& node = images_[i];
        PhysicalImage& p = physicalImages_[i];
        if (node.imported) {
            const ExternalImage& e = node.external;
            p = {e.image,       e.view,         e.mipViews,       e.arrayView,
                 e.layerViews, e.storageViews, e.storedBytesView};
            continue;
        }
        if (!node.versions.life.used() && !node.versions.exported)
            continue; // only culled passes use it
        ImageDesc desc = node.desc;
        desc.usage = node.usage;
        if ((desc.usage & kViewUsages) == 0) desc.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
        Image& image = cache_->image(allocator, node.name, desc); // named after the resource
        p.image = image.handle();
        p.view = image.view();
        for (uint32_t m = 0; m < desc.mipLevels; ++m)
            p.mipViews.push_back(image.mipView(m));
        if (desc.kind == ImageKind::Cube || desc.kind == ImageKind::Array2D)
            p.arrayView = image.arrayView();
        if (image.hasLayerViews())
            for (uint32_t m = 0; m < desc.mipLevels; ++m)
                for (uint32_t l = 0; l < desc.layers; ++l)
                    p.layerViews.push_back(image.layerView(m, l));
        if (image.hasStorageViews())
            for (uint32_t m = 0; m < desc.mipLevels; ++m)
                p.storageViews.push_back(image.storageView(m));
        if (image.hasStoredBytesView()) p.storedBytesView = image.storedBytesView();
    }
    for (size_t i = 0; i < buffers_.size(); ++i) {
        const BufferNode& node = buffers_[i];
        if (node.imported) {
            physicalBuffers_[i].buffer = node.external;
            continue;
        }
        if (!node.versions.life.used() && !node.versions.exported) continue;
        physicalBuffers_[i].buffer =
            cache_->buffer(allocator, node.name, node.desc.size, node.usage, node.desc.memory)
                .handle();
    }
    // This execution has claimed what it needs; what no recent execution claimed goes (see
    // TransientCache for why that is safe), so a resized viewer does not pile up old sizes.
    cache_->trim();
}

void RenderGraph::recordBarriers(const std::vector<BarrierRecord>& barriers,
                                 VkCommandBuffer cmd) const {
    if (barriers.empty()) return;
    std::vector<VkImageMemoryBarrier2> imageBarriers;
    std::vector<VkBufferMemoryBarrier2> bufferBarriers;
    for (const BarrierRecord& r : barriers) {
        if (r.kind == ResourceKind::Image) {
            VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
            b.srcStageMask = r.srcStage;
            b.srcAccessMask = r.srcAccess;
            b.dstStageMask = r.dstStage;
            b.dstAccessMask = r.dstAccess;
            b.oldLayout = r.oldLayout;
            b.newLayout = r.newLayout;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.image = physicalImages_[r.index].image;
            b.subresourceRange = {barrierAspect(images_[r.index].desc.format), r.range.baseMip,
                                  r.range.mipCount, r.range.baseLayer, r.range.layerCount};
            imageBarriers.push_back(b);
        } else {
            VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
            b.srcStageMask = r.srcStage;
            b.srcAccessMask = r.srcAccess;
            b.dstStageMask = r.dstStage;
            b.dstAccessMask = r.dstAccess;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.buffer = physicalBuffers_[r.index].buffer;
            b.offset = 0;
            b.size = VK_WHOLE_SIZE;
            bufferBarriers.push_back(b);
        }
    }
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = uint32_t(imageBarriers.size());
    dep.pImageMemoryBarriers = imageBarriers.data();
    dep.bufferMemoryBarrierCount = uint32_t(bufferBarriers.size());
    dep.pBufferMemoryBarriers = bufferBarriers.data();
    vkCmdPipelineBarrier2(cmd, &dep);
}

// The view a declared attachment renders through: a level view for a whole level (all layers;
// for a cube or array it is a 2D_ARRAY view, which layered rendering needs), the Image's 2D view
// of one layer for a single layer of a layered image.
VkImageView RenderGraph::attachmentView(const CompiledPass& pass, const ResourceUse& u) const {
    const ImageNode& node = images_[u.index];
    const PhysicalImage& p = physicalImages_[u.index];
    const uint32_t mip = u.range.baseMip;
    const bool oneLayer = !allLayers(u.range, node.desc);
    std::string what = "mip " + std::to_string(mip);
    VkImageView view = VK_NULL_HANDLE;
    if (oneLayer) {
        what += " layer " + std::to_string(u.range.baseLayer);
        const size_t i = size_t(mip) * node.desc.layers + u.range.baseLayer;
        if (i < p.layerViews.size()) view = p.layerViews[i];
    } else if (mip < p.mipViews.size()) {
        view = p.mipViews[mip];
    } else if (node.desc.mipLevels == 1) {
        view = p.view;
    }
    if (!view)
        throw Error("render graph: pass '" + pass.name + "' renders to " + what + " of '" +
                    node.name + "', which has no view for it" +
                    (oneLayer ? " (an imported image needs ExternalImage::layerViews)" : ""));
    return view;
}

// A graphics pass's viewport (the attachments' extent), scissor (PassBuilder::scissor clipped
// to the extent, else the extent) and winding, when its drawing begins.
static void setDrawState(const CompiledPass& pass, VkExtent2D extent, VkCommandBuffer cmd) {
    // Positive height, origin top-left: texel's shaders are written for Vulkan's y-down clip space.
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, extent};
    if (pass.scissor) {
        const VkRect2D& r = *pass.scissor;
        const auto clamp = [](int64_t v, int64_t lo, int64_t hi) { return std::clamp(v, lo, hi); };
        const int64_t x0 = clamp(r.offset.x, 0, extent.width),
                      y0 = clamp(r.offset.y, 0, extent.height),
                      x1 = clamp(int64_t(r.offset.x) + r.extent.width, x0, extent.width),
                      y1 = clamp(int64_t(r.offset.y) + r.extent.height, y0, extent.height);
        scissor = {{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
    }
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdSetFrontFace(cmd, pass.frontFace);
}

void RenderGraph::beginRendering(const CompiledPass& pass, VkCommandBuffer cmd) const {
    std::vector<VkRenderingAttachmentInfo> colors;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    bool hasDepth = false;
    VkExtent2D extent{0, 0};
    uint32_t layerCount = UINT32_MAX;
    for (const ResourceUse& u : pass.uses) {
        if (!u.attachment || u.kind != ResourceKind::Image) continue;
        const ImageNode& node = images_[u.index];
        const uint32_t layers = allLayers(u.range, node.desc) ? node.desc.layers : 1;
        const VkImageView view = attachmentView(pass, u);
        const VkExtent2D e = mipExtent2D(node.desc, u.range.baseMip);
        if (extent.width == 0) extent = e;
        // Attachments of different sizes: render the area they all cover.
        extent = {std::min(extent.width, e.width), std::min(extent.height, e.height)};
        layerCount = std::min(layerCount, layers);

        VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        a.imageView = view;
        a.imageLayout = accessInfo(u.access).layout;
        a.loadOp = loadOp(*u.attachment);
        a.storeOp = u.write ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_NONE;
        a.clearValue = u.attachment->clear;
        if (u.access == Access::ColorAttachment) {
            colors.push_back(a);
        } else {
            if (hasDepth)
                throw Error("render graph: pass '" + pass.name +
                            "' declares two depth attachments");
            depth = a;
            hasDepth = true;
        }
    }
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent};
    info.layerCount = layerCount;
    info.colorAttachmentCount = uint32_t(colors.size());
    info.pColorAttachments = colors.data();
    info.pDepthAttachment = hasDepth ? &depth : nullptr;
    vkCmdBeginRendering(cmd, &info);
    setDrawState(pass, extent, cmd);
}

void RenderGraph::recordPass(Context& context, uint32_t passIndex, VkCommandBuffer cmd,
                             GpuTimer* timer, bool approximateTimes) {
    const CompiledPass& pass = passes_[passIndex];
    const PassNode& node = nodes_[pass.declIndex];
    context.beginLabel(cmd, pass.name);
    const bool timed = timer && timer->available();
    const uint32_t slot = timed ? timer->begin(cmd, pass.name, approximateTimes) : 0;
    recordBarriers(pass.barriers, cmd);
    bool rendering = false;
    if (pass.kind == PassKind::Graphics)
        for (const ResourceUse& u : pass.uses)
            rendering = rendering || u.attachment.has_value();
    if (rendering) beginRendering(pass, cmd);
    node.execute(PassResources(*this, context, pass.declIndex), cmd);
    if (rendering) vkCmdEndRendering(cmd);
    if (timed) timer->end(cmd, slot);
    context.endLabel(cmd);
}

void RenderGraph::execute(Context& context, Allocator& allocator, VkCommandBuffer cmd,
                          GpuTimer* timer) {
    if (!compiled_) compile();
    createTransients(allocator);
    if (timer) timer->reset(cmd);
    // Each pass's own viewport, scissor and winding, in a rendering another pass began (that
    // pass may have changed them: an overlay sets a scissor per draw).
    const auto restoreRenderingState = [&](const CompiledPass& pass) {
        VkExtent2D extent{UINT32_MAX, UINT32_MAX};
        for (const ResourceUse& u : pass.uses) {
            if (!u.attachment) continue;
            const VkExtent2D e = mipExtent2D(images_[u.index].desc, u.range.baseMip);
            extent = {std::min(extent.width, e.width), std::min(extent.height, e.height)};
        }
        setDrawState(pass, extent, cmd);
    };
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        // llvmpipe bins draws and rasterizes later, so timestamps between graphics passes in one
        // command buffer misattribute time (LAVAPIPE.md): flag them.
        const bool approximate = passes_[p].kind == PassKind::Graphics;
        const bool continues = p > 0 && drawsInRenderingOf(passes_[p - 1], passes_[p]);
        const bool staysOpen =
            p + 1 < passes_.size() && drawsInRenderingOf(passes_[p], passes_[p + 1]);
        if (!continues && !staysOpen) {
            recordPass(context, p, cmd, timer, approximate);
            continue;
        }
        // recordPass, except that the rendering is begun by the first pass of the run (its
        // barriers recorded before it; the others' are attachment barriers the run needs none
        // of) and ended by the last.
        const CompiledPass& pass = passes_[p];
        context.beginLabel(cmd, pass.name);
        const bool timed = timer && timer->available();
        const uint32_t slot = timed ? timer->begin(cmd, pass.name, approximate) : 0;
        if (continues) {
            restoreRenderingState(pass);
        } else {
            recordBarriers(pass.barriers, cmd);
            beginRendering(pass, cmd);
        }
        nodes_[pass.declIndex].execute(PassResources(*this, context, pass.declIndex), cmd);
        if (!staysOpen) vkCmdEndRendering(cmd);
        if (timed) timer->end(cmd, slot);
        context.endLabel(cmd);
    }
    if (!finalBarriers_.empty()) {
        context.beginLabel(cmd, "render graph exports");
        recordBarriers(finalBarriers_, cmd);
        context.endLabel(cmd);
    }
}

std::vector<PassTiming> RenderGraph::run(Context& context, Allocator& allocator,
                                         RunOptions options) {
    if (!compiled_) compile();
    std::unique_ptr<GpuTimer> timer;
    if (options.timings) {
        if (context.features().timestamps)
            timer = std::make_unique<GpuTimer>(context, uint32_t(passes_.size()) + 1);
        else
            std::fprintf(stderr,
                         "render graph: %s has no timestamp queries; pass timings skipped\n",
                         context.deviceName().c_str());
    }
    if (!options.submitPerPass) {
        context.submitAndWait(
            [&](VkCommandBuffer cmd) { execute(context, allocator, cmd, timer.get()); });
        return timer ? timer->results() : std::vector<PassTiming>{};
    }

    // One submit-and-wait per pass: nothing else is in flight, so each pass's time is its own.
    // Compute and transfer passes keep their timestamps (right on lavapipe); a graphics pass
    // gets the wall time of its submit-and-wait, since llvmpipe may rasterize binned draws
    // after the closing timestamp. That includes the submit overhead (~80 us on lavapipe).
    createTransients(allocator);
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        const auto start = std::chrono::steady_clock::now();
        context.submitAndWait([&](VkCommandBuffer cmd) {
            if (p == 0 && timer) timer->reset(cmd);
            recordPass(context, p, cmd, timer.get(), false);
            if (p + 1 == passes_.size()) recordBarriers(finalBarriers_, cmd);
        });
        const double wallMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        if (timer && passes_[p].kind == PassKind::Graphics) timer->overrideMs(p, wallMs, false);
    }
    if (passes_.empty() && !finalBarriers_.empty())
        context.submitAndWait([&](VkCommandBuffer cmd) { recordBarriers(finalBarriers_, cmd); });
    return timer ? timer->results() : std::vector<PassTiming>{};
}

VkImage RenderGraph::physicalImage(ImageHandle image) const {
    imageNode(image, "physicalImage");
    if (physicalImages_.size() != images_.size())
        throw Error("render graph: physicalImage() needs execute() first");
    return physicalImages_[image.index].image;
}

VkBuffer RenderGraph::physicalBuffer(BufferHandle buffer) const {
    bufferNode(buffer, "physicalBuffer");
    if (physicalBuffers_.size() != buffers_.size())
        throw Error("render graph: physicalBuffer() needs execute() first");
    return physicalBuffers_[buffer.index].buffer;
}

} // namespace texel
