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
      tonemap_(ctx, samplers_, displayFormat), camera_(scene.camera) {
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
                techniques_.push_back({name, findTechnique(name).create(ctx_, samplers_), {}});
                it = names.end() - 1;
            }
            techniques_[it - names.begin()].draws.push_back(i);
        }
        std::stable_partition(techniques_.begin(), techniques_.end(),
                              [](const TechniqueDraws& t) { return !t.technique->blended(); });

        shadowPlan_ = planShadows(gpuScene_->scene(), gpuScene_->worldBounds());
        for (const TechniqueDraws& t : techniques_) {
            if (!t.technique->castsShadows()) continue;
            if (t.technique->recordsOwnShadow())
                casters_.own.push_back({t.technique.get(), t.draws});
            else
                casters_.meshDraws.insert(casters_.meshDraws.end(), t.draws.begin(), t.draws.end());
        }
        variant_.shadows = !shadowPlan_.empty();
        variant_.uber = options.uberShaders;
        // Pipelines are created here, not on the first frame's path.
        shadows_.prepare(shadowPlan_, allocator_);
        for (const TechniqueDraws& t : techniques_)
            t.technique->prepare(*gpuScene_, t.draws, variant_);
        if (!scene.decals.empty())
            decals_ = std::make_unique<DecalRenderer>(ctx_, allocator_, samplers_, *gpuScene_,
                                                      variant_, options.decals);
    });
    enterTechniqueStages();
}

void FrameRenderer::enterTechniqueStages() {
    // The techniques are looked up when a view is recorded, so the stages follow changes to
    // which technique draws what.
    for (const bool blended : {false, true})
        addStage(blended ? FrameStage::Blended : FrameStage::Opaque,
                 blended ? "blended techniques" : "opaque techniques",
                 [this, blended](RenderGraph& g, FrameResources& v) {
                     for (const TechniqueDraws& t : techniques_) {
                         if (t.technique->blended() != blended) continue;
                         const std::vector<uint32_t> shown = v.shown(t.draws);
                         if (!shown.empty()) t.technique->record(g, v, *gpuScene_, shown);
                     }
                 });
    addStage(FrameStage::Decals, "decals", [this](RenderGraph& g, FrameResources& v) {
        if (decals_) decals_->record(g, v);
    });
}

void FrameRenderer::addStage(FrameStage stage, std::string name, StageRecorder record) {
    // After the last entry of the same or an earlier stage.
    auto at = std::find_if(stages_.begin(), stages_.end(),
                           [stage](const StageEntry& e) { return e.stage > stage; });
    stages_.insert(at, StageEntry{stage, std::move(name), std::move(record)});
}

namespace {

// The view's FrameUniforms in a buffer of the graph's, written by a transfer pass: each view has
// its own, and no host buffer is shared between frames.
BufferHandle writeUniforms(RenderGraph& graph, const std::string& name, const FrameUniforms& u) {
    struct Data {
        BufferHandle buffer;
    };
    const BufferHandle buffer =
        graph.createBuffer(name, {sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT});
    return graph
        .addPass<Data>(
            "write " + name, PassKind::Transfer,
            [&](PassBuilder& b, Data& d) { d.buffer = b.write(buffer, Access::TransferDst); },
            [u](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                static_assert(sizeof(FrameUniforms) % 4 == 0 && sizeof(FrameUniforms) <= 65536,
                              "vkCmdUpdateBuffer's limits");
                vkCmdUpdateBuffer(cmd, res.buffer(d.buffer), 0, sizeof(u), &u);
            })
        .buffer;
}

FrameUniforms viewUniforms(const FrameUniforms& lights, const ViewCamera& camera) {
    FrameUniforms u = lights;
    setViewUniforms(u, camera.viewProj(), camera.position, camera.far);
    return u;
}

} // namespace

FrameRenderer::FrameShared FrameRenderer::beginFrame(RenderGraph& graph, VkExtent2D extent) {
    graph.useTransientCache(transients_);
    FrameShared shared;
    shared.lights = makeLightUniforms(gpuScene_->scene());
    applyShadowPlan(shadowPlan_, shared.lights);
    shared.mainExtent = extent;
    shared.mainUniforms =
        writeUniforms(graph, "frame uniforms", viewUniforms(shared.lights, mainView(extent).camera));
    shared.scene = gpuScene_->import(graph);
    // The shadow stage: the casters read the main view's uniforms (their light's matrices) and
    // extent (tessellated casters take their levels from the main camera's pixels).
    FrameResources casters;
    casters.extent = extent;
    casters.camera = mainView(extent).camera;
    casters.variant = variant_;
    casters.uniforms = shared.mainUniforms;
    casters.scene = shared.scene;
    shadows_.record(graph, casters, *gpuScene_, shadowPlan_, casters_);
    shared.shadowMaps = casters.shadowMaps;
    shared.shadowSampler = casters.shadowSampler;
    return shared;
}

ViewDesc FrameRenderer::mainView(VkExtent2D extent) const {
    ViewDesc view;
    view.camera = ViewCamera::of(camera_, float(extent.width) / float(extent.height));
    view.extent = extent;
    return view;
}

ViewOutput FrameRenderer::recordView(RenderGraph& graph, const FrameShared& shared,
                                     const ViewDesc& desc, bool nested) const {
    FrameResources frame;
    frame.extent = desc.extent;
    frame.variant = variant_;
    frame.background = gpuScene_->scene().output.background;
    frame.camera = desc.camera;
    frame.frontFace =
        desc.camera.mirrored() ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    frame.viewName = desc.name;
    const bool main = desc.name.empty();
    frame.uniforms = main ? shared.mainUniforms
                          : writeUniforms(graph, desc.name + " uniforms",
                                          viewUniforms(shared.lights, desc.camera));
    const std::string prefix = main ? "" : desc.name + " ";
    frame.hdr = desc.color.valid()
                    ? desc.color
                    : graph.createImage(prefix + "hdr color", {ImageKind::Image2D, kHdrFormat,
                                                               desc.extent.width,
                                                               desc.extent.height});
    frame.hdrLayer = desc.layer;
    frame.depth = graph.createImage(prefix + "depth", {ImageKind::Image2D, kDepthFormat,
                                                       desc.extent.width, desc.extent.height});
    frame.shadowMaps = shared.shadowMaps;
    frame.shadowSampler = shared.shadowSampler;
    frame.scene = shared.scene;
    if (!desc.hidden.empty()) {
        frame.hidden.assign(gpuScene_->draws().size(), false);
        for (uint32_t i : desc.hidden)
            if (i < frame.hidden.size()) frame.hidden[i] = true;
    }
    if (!nested)
        frame.recordView = [this, &shared](RenderGraph& g, const ViewDesc& v) {
            return recordView(g, shared, v, true);
        };
    for (const StageEntry& stage : stages_)
        stage.record(graph, frame);
    if (!frame.drawn()) clearColor(graph, frame); // nothing drawn: the background
    return {frame.hdr, frame.depth};
}

ImageHandle FrameRenderer::addFrame(RenderGraph& graph, VkExtent2D extent, ImageHandle display,
                                    ImageHandle* hdrOut, ImageHandle* depthOut) {
    const FrameShared shared = beginFrame(graph, extent);
    const ViewOutput main = recordView(graph, shared, mainView(extent));
    if (hdrOut) *hdrOut = main.color;
    if (depthOut) *depthOut = main.depth;
    return tonemap_.record(graph, main.color, gpuScene_->scene().output.exposure, ToneMap::Clamp,
                           display);
}

void FrameRenderer::clearColor(RenderGraph& graph, FrameResources& frame) {
    struct Data {
        ImageHandle color;
    };
    frame.hdr = graph
                    .addPass<Data>(
                        frame.passName("clear"), PassKind::Graphics,
                        [&](PassBuilder& b, Data& d) {
                            d.color = frame.colorAttachment(b);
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
