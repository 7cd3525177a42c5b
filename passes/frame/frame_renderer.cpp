#include "passes/frame/frame_renderer.h"

#include "engine/core/out_of_memory.h"
#include "engine/render/upload.h"
#include "passes/mipgen/mip_generator.h"
#include "passes/normal/normal_map_generator.h"
#include "passes/parallax/height_max.h"
#include "passes/sat/texture_sat.h"

#include <algorithm>

namespace texel {
namespace {

Scene checked(Scene scene) {
    checkTechniques(scene);
    return scene;
}

} // namespace

FrameRenderer::FrameRenderer(Context& ctx, Allocator& allocator, const Scene& scene,
                             VkFormat displayFormat, const FrameRendererOptions& options)
    : ctx_(ctx), allocator_(allocator), samplers_(ctx), shadows_(ctx, samplers_),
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
    TextureSat textureSat(ctx);
    SatRecorder sat = [&](RenderGraph& g, ImageHandle texture, const Image& image,
                          BufferHandle table,
                          BufferHandle mean) { textureSat.record(g, texture, image, table, mean); };
    NormalMapGenerator normalMaps(ctx, samplers_, mipGenerator);
    HeightMaxChain heightMax(ctx, samplers_, mipGenerator);
    duringStage("uploading the scene's meshes and textures", [&] {
        gpuScene_ = std::make_unique<GpuScene>(
            ctx, allocator, checked(scene), mips, sat,
            std::vector<DerivedImageRecorder>{normalMaps.recorder(), heightMax.recorder()});
    });
    // Technique instances, shadow plan, pipelines (created here, not on the first frame's path)
    // and decals.
    duringStage("creating the techniques' pipelines", [&] {
        // One instance per technique the meshes use, owning their draws.
        const std::vector<GpuDraw>& draws = gpuScene_->draws();
        std::vector<std::string> names;
        for (uint32_t i = 0; i < draws.size(); ++i) {
            const std::string& name = draws[i].instance->material.technique;
            auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end()) {
                names.push_back(name);
                techniques_.push_back({findTechnique(name).create(ctx_, samplers_), {}});
                it = names.end() - 1;
            }
            techniques_[it - names.begin()].draws.push_back(i);
        }
        std::stable_partition(techniques_.begin(), techniques_.end(),
                              [](const TechniqueDraws& t) { return !t.technique->blended(); });

        shadowPlan_ = planShadows(gpuScene_->scene(), gpuScene_->worldBounds());
        for (const TechniqueDraws& t : techniques_) {
            if (t.technique->blended()) continue; // blended surfaces do not cast by default
            if (t.technique->recordsOwnShadow())
                casters_.own.push_back({t.technique.get(), t.draws});
            else
                casters_.meshDraws.insert(casters_.meshDraws.end(), t.draws.begin(), t.draws.end());
        }
        variant_.shadows = !shadowPlan_.empty();
        variant_.uber = options.uberShaders;
        // Pipelines are created here, not on the first frame's path.
        shadows_.prepare(shadowPlan_);
        for (const TechniqueDraws& t : techniques_)
            t.technique->prepare(*gpuScene_, t.draws, variant_);
        if (!scene.decals.empty())
            decals_ = std::make_unique<DecalRenderer>(ctx_, allocator_, samplers_, *gpuScene_,
                                                      variant_, options.decals);
    });
}

ImageHandle FrameRenderer::addFrame(RenderGraph& graph, VkExtent2D extent, ImageHandle display,
                                    ImageHandle* hdrOut, ImageHandle* depthOut) {
    Scene view = gpuScene_->scene();
    view.camera = camera_;
    FrameUniforms uniforms = makeFrameUniforms(view, float(extent.width) / float(extent.height));
    applyShadowPlan(shadowPlan_, uniforms);
    frameBuffer_.write(&uniforms, sizeof(uniforms));

    graph.useTransientCache(transients_);
    FrameResources frame;
    frame.extent = extent;
    frame.variant = variant_;
    frame.background = view.output.background;
    frame.uniforms =
        graph.importBuffer(frameBuffer_.name(), frameBuffer_.handle(), frameBuffer_.size());
    frame.hdr = graph.createImage("hdr color",
                                  {ImageKind::Image2D, kHdrFormat, extent.width, extent.height});
    frame.depth =
        graph.createImage("depth", {ImageKind::Image2D, kDepthFormat, extent.width, extent.height});
    frame.scene = gpuScene_->import(graph);
    shadows_.record(graph, frame, *gpuScene_, shadowPlan_, casters_);
    // Decals go over the opaque surfaces and under the blended ones.
    for (const TechniqueDraws& t : techniques_)
        if (!t.technique->blended()) t.technique->record(graph, frame, *gpuScene_, t.draws);
    if (decals_) decals_->record(graph, frame);
    for (const TechniqueDraws& t : techniques_)
        if (t.technique->blended()) t.technique->record(graph, frame, *gpuScene_, t.draws);
    if (!frame.drawn()) clearColor(graph, frame); // a scene without meshes shows its background
    if (hdrOut) *hdrOut = frame.hdr;
    if (depthOut) *depthOut = frame.depth;
    return tonemap_.record(graph, frame.hdr, view.output.exposure, ToneMap::Clamp, display);
}

void FrameRenderer::clearColor(RenderGraph& graph, FrameResources& frame) {
    struct Data {
        ImageHandle color;
    };
    frame.hdr = graph
                    .addPass<Data>(
                        "clear", PassKind::Graphics,
                        [&](PassBuilder& b, Data& d) {
                            d.color = b.colorAttachment(frame.hdr, frame.colorLoad());
                        },
                        [](const PassResources&, const Data&, VkCommandBuffer) {})
                    .color;
}

RenderResult FrameRenderer::render(const RenderRequest& request) {
    const Output& out = gpuScene_->scene().output;
    RenderGraph graph;
    ImageHandle hdr, depth;
    std::unique_ptr<Readback> displayReadback, hdrReadback, depthReadback;
    duringStage("building the frame's render graph", [&] {
        ImageHandle display = addFrame(graph, VkExtent2D{out.width, out.height}, {}, &hdr, &depth);
        displayReadback = std::make_unique<Readback>(allocator_, graph, display,
                                                     graph.imageDesc(display), "display");
        if (request.readHdr)
            hdrReadback =
                std::make_unique<Readback>(allocator_, graph, hdr, graph.imageDesc(hdr), "hdr");
        if (request.readDepth)
            depthReadback = std::make_unique<Readback>(allocator_, graph, depth,
                                                       graph.imageDesc(depth), "depth");
    });

    RunOptions options;
    options.timings = request.timings;
    options.submitPerPass = request.submitPerPass;
    RenderResult result;
    // Compiling the graph, creating its transient images and buffers, recording and submitting.
    result.timings = duringStage("rendering the frame (" + std::to_string(out.width) + "x" +
                                     std::to_string(out.height) + ")",
                                 [&] { return graph.run(ctx_, allocator_, options); });
    duringStage("reading the frame back", [&] {
        result.graphDump = graph.dump();
        result.graphDot = graph.graphviz();
        result.display = displayReadback->result();
        if (hdrReadback) result.hdr = hdrReadback->result();
        if (depthReadback) result.depth = depthReadback->result();
    });
    return result;
}

} // namespace texel
