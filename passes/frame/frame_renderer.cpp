#include "passes/frame/frame_renderer.h"

#include "engine/render/upload.h"
#include "passes/mipgen/mip_generator.h"

namespace texel {

FrameRenderer::FrameRenderer(Context& ctx, Allocator& allocator, const Scene& scene,
                             VkFormat displayFormat)
    : ctx_(ctx), allocator_(allocator), samplers_(ctx),
      technique_(findTechnique(scene.technique).create(ctx, samplers_)),
      tonemap_(ctx, samplers_, displayFormat), camera_(scene.camera),
      frameBuffer_(allocator, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                   MemoryUsage::Upload, "frame uniforms") {
    // Scene textures get the compute box chain (exact box weights for odd sizes, sRGB averaged in
    // linear light) wherever passes/mipgen takes them; the rest keep blits.
    // GpuScene runs its upload graph before it returns, so the generator can be local.
    MipGenerator mipGenerator(ctx);
    MipChainRecorder mips;
    mips.takes = [&](const ImageDesc& d) { return mipGenerator.takes(d); };
    mips.prepare = MipGenerator::prepareImage;
    mips.record = [&](RenderGraph& g, ImageHandle h, const ImageDesc& d, const std::string& n) {
        return mipGenerator.record(g, h, d, MipFilter::Box, n);
    };
    gpuScene_ = std::make_unique<GpuScene>(ctx, allocator, scene, mips);
}

ImageHandle FrameRenderer::addFrame(RenderGraph& graph, VkExtent2D extent, ImageHandle display,
                                    ImageHandle* hdrOut) {
    Scene view = gpuScene_->scene();
    view.camera = camera_;
    const FrameUniforms uniforms =
        makeFrameUniforms(view, float(extent.width) / float(extent.height));
    frameBuffer_.write(&uniforms, sizeof(uniforms));

    graph.useTransientCache(transients_);
    BufferHandle frame =
        graph.importBuffer(frameBuffer_.name(), frameBuffer_.handle(), frameBuffer_.size());
    ImageHandle hdr = technique_->record(graph, *gpuScene_, frame, extent);
    if (hdrOut) *hdrOut = hdr;
    const Output& out = gpuScene_->scene().output;
    return tonemap_.record(graph, hdr, out.exposure, ToneMap::Clamp, display);
}

RenderResult FrameRenderer::render(const RenderRequest& request) {
    const Output& out = gpuScene_->scene().output;
    RenderGraph graph;
    ImageHandle hdr;
    ImageHandle display = addFrame(graph, VkExtent2D{out.width, out.height}, {}, &hdr);
    Readback displayReadback(allocator_, graph, display, graph.imageDesc(display), "display");
    std::unique_ptr<Readback> hdrReadback;
    if (request.readHdr)
        hdrReadback =
            std::make_unique<Readback>(allocator_, graph, hdr, graph.imageDesc(hdr), "hdr");

    RunOptions options;
    options.timings = request.timings;
    options.submitPerPass = request.submitPerPass;
    RenderResult result;
    result.timings = graph.run(ctx_, allocator_, options);
    result.graphDump = graph.dump();
    result.graphDot = graph.graphviz();
    result.display = displayReadback.result();
    if (hdrReadback) result.hdr = hdrReadback->result();
    return result;
}

} // namespace texel
