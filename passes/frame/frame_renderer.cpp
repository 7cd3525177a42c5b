#include "passes/frame/frame_renderer.h"

#include "engine/core/out_of_memory.h"
#include "engine/render/pipeline_count.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_write.h"
#include "engine/scene/solid_texture.h"
#include "passes/displacement/height_range.h"
#include "passes/envmap/background_pass.h"
#include "passes/envmap/environment_map.h"
#include "passes/mipgen/mip_generator.h"
#include "passes/normal/normal_map_generator.h"
#include "passes/parallax/height_max.h"
#include "passes/procedural/procedural_height.h"
#include "passes/procedural/solid_volume.h"
#include "passes/procedural/spectral_field.h"
#include "passes/sat/texture_sat.h"

#include <algorithm>
#include <chrono>

namespace texel {
namespace {

Scene checked(Scene scene) {
    checkTechniques(scene);
    return scene;
}

// Blended draws over each other: the farthest first, by the distance from the eye to the
// centre of each draw's world-space bounds (the mesh's box under its transform), so a nearer
// surface blends over a farther one; ties keep the scene's order.
void sortBackToFront(std::vector<uint32_t>& draws, const GpuScene& scene, glm::vec3 eye) {
    auto distance = [&](uint32_t i) {
        const GpuDraw& d = scene.draws()[i];
        const glm::vec3 c(d.constants.model * glm::vec4(d.mesh->bounds.center(), 1.0f));
        return glm::dot(c - eye, c - eye);
    };
    std::stable_sort(draws.begin(), draws.end(),
                     [&](uint32_t a, uint32_t b) { return distance(a) > distance(b); });
}

} // namespace

FrameRenderer::FrameRenderer(Context& ctx, Allocator& allocator, const Scene& scene,
                             VkFormat displayFormat, const FrameRendererOptions& options)
    : ctx_(ctx), allocator_(allocator), samplers_(ctx), options_(options),
      shadows_(ctx, samplers_), tonemap_(ctx, samplers_, displayFormat),
      displayFormat_(displayFormat), camera_(scene.camera) {
    // Scene textures get the compute box chain (exact box weights for odd sizes, sRGB averaged in
    // linear light) wherever passes/mipgen takes them; the rest keep blits. The generators stay:
    // a live change may upload or derive images (apply).
    mipGenerator_ = std::make_unique<MipGenerator>(ctx);
    mips_.takes = [this](const ImageDesc& d) { return mipGenerator_->takes(d); };
    mips_.prepare = MipGenerator::prepareImage;
    mips_.record = [this](RenderGraph& g, ImageHandle h, const ImageDesc& d,
                          const std::string& n) {
        return mipGenerator_->record(g, h, d, MipFilter::Box, n);
    };
    textureSat_ = std::make_unique<TextureSat>(ctx);
    sat_ = [this](RenderGraph& g, ImageHandle texture, const Image& image, BufferHandle table,
                  BufferHandle mean) { textureSat_->record(g, texture, image, table, mean); };
    normalMaps_ = std::make_unique<NormalMapGenerator>(ctx, samplers_, *mipGenerator_);
    heightMax_ = std::make_unique<HeightMaxChain>(ctx, samplers_, *mipGenerator_);
    // Its pipelines are made on the first synthesis (most scenes have no spectral texture).
    spectralFields_ = std::make_unique<SpectralFieldSynth>(ctx);
    solidVolumes_ = std::make_unique<SolidVolumeBaker>(ctx, allocator, spectralFields_.get());
    // A baked solid volume first (texture spectral3d's height is baked from it), then a baked
    // procedural height: the normal map and the quadtree derive from it.
    derived_ = {
        solidVolumes_->recorder(),
        proceduralHeightRecorder(ctx, allocator, samplers_, *mipGenerator_, *spectralFields_),
        normalMaps_->recorder(),
        heightMax_->recorder(),
        heightRangeRecorder(ctx, samplers_, *mipGenerator_),
        spectralFields_->recorder()};
    duringStage("uploading the scene's meshes and textures", [&] {
        gpuScene_ =
            std::make_unique<GpuScene>(ctx, allocator, checked(scene), mips_, sat_, derived_,
                                       options.colorTextureStorage);
    });
    if (scene.environment.present())
        duringStage("making the environment's cube map", [&] {
            environment_ = std::make_unique<EnvironmentMap>(
                ctx, allocator, samplers_, scene.environment, mips_,
                options.environmentCubeMipmapMode);
            if (scene.environment.background) {
                background_ = std::make_unique<BackgroundPass>(ctx, options.background);
                addStage(FrameStage::Background, "environment background",
                         [this](RenderGraph& g, FrameResources& v) { background_->record(g, v); });
            }
        });
    // Technique instances, shadow plan, pipelines (created here, not on the first frame's path)
    // and decals.
    duringStage("creating the techniques' pipelines", [&] {
        assignTechniques();
        variant_.uber = options.uberShaders;
        variant_.solidLevelZeroWhenMagnified = options.solidLevelZeroWhenMagnified;
        variant_.isotropicWhenRound = options.isotropicWhenRound;
        planShadowMaps();
        fitVariant();
        for (const TechniqueDraws& t : techniques_)
            t.technique->prepare(*gpuScene_, t.draws, variant_);
        if (!scene.decals.empty())
            decals_ = std::make_unique<DecalRenderer>(ctx_, allocator_, samplers_, *gpuScene_,
                                                      variant_, options.decals);
    });
    enterTechniqueStages();
    techniqueStagesEntered_ = true;
}

void FrameRenderer::enterTechniqueStages() {
    // The techniques are looked up when a view is recorded, so the stages follow changes to
    // which technique draws what.
    for (const bool blended : {false, true})
        addStage(blended ? FrameStage::Blended : FrameStage::Opaque,
                 blended ? "blended techniques" : "opaque techniques",
                 [this, blended](RenderGraph& g, FrameResources& v) {
                     for (const TechniqueDraws& t : techniques_) {
                         std::vector<uint32_t> shown;
                         for (uint32_t i : v.shown(t.draws))
                             if (t.technique->drawsBlended(
                                     gpuScene_->draws()[i].instance->material) == blended)
                                 shown.push_back(i);
                         if (blended) sortBackToFront(shown, *gpuScene_, v.camera.position);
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
    if (!techniqueStagesEntered_) return; // the constructor's own
    stagesAdded_ = true;
    const FrameVariant before = variant_;
    fitVariant();
    if (variant_ != before) prepareAll(); // a stage of unknown needs: HDR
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
    if (environment_) shared.environment = environment_->import(graph);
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
    // The clear colour of a display target is what the tonemap pass would make of it.
    if (drawsDisplayDirectly())
        frame.background =
            glm::clamp(frame.background * gpuScene_->scene().output.exposure, 0.0f, 1.0f);
    frame.camera = desc.camera;
    frame.frontFace =
        desc.camera.mirrored() ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    frame.viewName = desc.name;
    frame.scissor = desc.scissor;
    const bool main = desc.name.empty();
    frame.uniforms = main ? shared.mainUniforms
                          : writeUniforms(graph, desc.name + " uniforms",
                                          viewUniforms(shared.lights, desc.camera));
    const std::string prefix = main ? "" : desc.name + " ";
    frame.hdr = desc.color.valid()
                    ? desc.color
                    : graph.createImage(prefix + (drawsDisplayDirectly() ? "display" : "hdr color"),
                                        {ImageKind::Image2D, variant_.colorFormat(),
                                         desc.extent.width, desc.extent.height});
    frame.hdrLayer = desc.layer;
    frame.depth = graph.createImage(prefix + "depth", {ImageKind::Image2D, kDepthFormat,
                                                       desc.extent.width, desc.extent.height});
    frame.shadowMaps = shared.shadowMaps;
    frame.shadowSampler = shared.shadowSampler;
    frame.scene = shared.scene;
    frame.environment = shared.environment;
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

FrameRenderer::~FrameRenderer() = default;

std::vector<std::string> FrameRenderer::assignTechniques() {
    std::vector<TechniqueDraws> previous = std::move(techniques_);
    techniques_.clear();
    for (TechniqueDraws& t : idle_)
        previous.push_back(std::move(t));
    idle_.clear();
    std::vector<std::string> created;
    const std::vector<GpuDraw>& draws = gpuScene_->draws();
    for (uint32_t i = 0; i < draws.size(); ++i) {
        const std::string& name = draws[i].instance->material.technique;
        auto it = std::find_if(techniques_.begin(), techniques_.end(),
                               [&](const TechniqueDraws& t) { return t.name == name; });
        if (it == techniques_.end()) {
            auto old = std::find_if(previous.begin(), previous.end(),
                                    [&](const TechniqueDraws& t) { return t.name == name; });
            std::unique_ptr<Technique> technique;
            if (old != previous.end()) {
                technique = std::move(old->technique);
            } else {
                technique = findTechnique(name).create(ctx_, samplers_);
                created.push_back(name);
            }
            techniques_.push_back({name, std::move(technique), {}});
            it = techniques_.end() - 1;
        }
        it->draws.push_back(i);
    }
    // Instances no mesh uses any more wait, with their pipelines, for a mesh to come back.
    for (TechniqueDraws& t : previous)
        if (t.technique) idle_.push_back({t.name, std::move(t.technique), {}});
    std::stable_partition(techniques_.begin(), techniques_.end(),
                          [](const TechniqueDraws& t) { return !t.technique->blended(); });
    casters_ = {};
    for (const TechniqueDraws& t : techniques_) {
        if (!t.technique->castsShadows()) continue;
        if (t.technique->recordsOwnShadow())
            casters_.own.push_back({t.technique.get(), t.draws});
        else
            casters_.meshDraws.insert(casters_.meshDraws.end(), t.draws.begin(), t.draws.end());
    }
    return created;
}

void FrameRenderer::fitVariant() {
    const Scene& scene = gpuScene_->scene();
    variant_.lights = int32_t(std::min<size_t>(scene.lights.size(), kMaxLights));
    variant_.pointLights = 0;
    variant_.greyLights = 0;
    for (int32_t i = 0; i < variant_.lights; ++i) {
        const Light& l = scene.lights[size_t(i)];
        if (l.type == Light::Type::Point) variant_.pointLights |= 1 << i;
        // As makeLightUniforms writes it: colour * intensity.
        const glm::vec3 c = l.color * l.intensity;
        if (c.r == c.g && c.g == c.b) variant_.greyLights |= 1 << i;
    }
    // Decals blend; the environment's background pass writes either format. Blending over a
    // clamped display target is not blending HDR radiance then clamping.
    bool direct = options_.directDisplay && !stagesAdded_ && scene.decals.empty();
    for (const TechniqueDraws& t : techniques_) {
        direct = direct && t.technique->writesDisplay() && !t.technique->blended();
        for (uint32_t i : t.draws)
            direct = direct && !t.technique->drawsBlended(gpuScene_->draws()[i].instance->material);
    }
    variant_.display = direct ? displayFormat_ : VK_FORMAT_UNDEFINED;
    // Its pipeline for this variant, before a frame needs it (none is made on a frame's path).
    if (background_) background_->prepare(variant_);
}

void FrameRenderer::prepareAll() {
    for (const TechniqueDraws& t : techniques_)
        t.technique->prepare(*gpuScene_, t.draws, variant_);
    if (decals_)
        decals_ = std::make_unique<DecalRenderer>(ctx_, allocator_, samplers_, *gpuScene_,
                                                  variant_, options_.decals);
}

void FrameRenderer::planShadowMaps() {
    shadowPlan_ = planShadows(gpuScene_->scene(), gpuScene_->worldBounds());
    variant_.shadows = !shadowPlan_.empty();
    // Pipelines (or the empty plan's cleared map) here, not on the first frame's path.
    shadows_.prepare(shadowPlan_, allocator_);
}

ChangeResult FrameRenderer::apply(const std::vector<std::string>& changes) {
    const auto start = std::chrono::steady_clock::now();
    // Checks, on the CPU only: the loader's (changedScene), the techniques', what may change.
    Scene before = gpuScene_->scene();
    before.camera = camera_;
    return applyChecked(changedScene(before, changes), start);
}

ChangeResult FrameRenderer::applyScene(Scene target) {
    return applyChecked(std::move(target), std::chrono::steady_clock::now());
}

ChangeResult FrameRenderer::applyChecked(Scene after,
                                         std::chrono::steady_clock::time_point start) {
    const uint64_t pipelinesBefore = pipelinesCreated();
    const uint32_t uploadsBefore = gpuScene_->uploadGraphsRun();
    ChangeResult result;
    Scene before = gpuScene_->scene();
    before.camera = camera_;
    checkTechniques(after);
    result.plan = planSceneChange(before, after);
    const SceneChangePlan plan = result.plan;

    // The device. A technique's prepare() may still refuse a mesh (bump: an OBJ without uv):
    // then the scene before the change is taken back, which needs no new image or pipeline.
    try {
        takeScene(after, plan);
    } catch (const InputError&) {
        takeScene(before, plan);
        throw;
    }

    result.pipelinesCreated = pipelinesCreated() - pipelinesBefore;
    result.uploadGraphs = gpuScene_->uploadGraphsRun() - uploadsBefore;
    // The class is what the change cost: a value a derived image follows (a derived normal
    // map's height_scale) costs a derivation, shadows switched on or off every lit pipeline.
    if (result.pipelinesCreated) result.plan.kind = std::max(result.plan.kind, ChangeKind::Pipeline);
    if (result.uploadGraphs) result.plan.kind = std::max(result.plan.kind, ChangeKind::Image);
    result.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    return result;
}

void FrameRenderer::takeScene(const Scene& target, const SceneChangePlan& plan) {
    // Images first: their files are decoded and checked before anything changes, so an
    // InputError there leaves the renderer as it was.
    if (!plan.meshes.empty()) gpuScene_->updateMeshes(target, plan.meshes, mips_, sat_, derived_);
    gpuScene_->setSceneValues(target);
    camera_ = target.camera;
    if (!plan.techniqueMoves.empty()) assignTechniques();
    const FrameVariant variant = variant_;
    // The plan fits the maps to the lights and the scene's bounds; which draws cast is
    // casters_, made again by assignTechniques.
    if (plan.shadows || plan.transforms) planShadowMaps();
    fitVariant();
    if (variant_ != variant) {
        // Shadows on or off, the light count or direct display: lighting.glsl's
        // and frame.glsl's constants in every lit pipeline.
        for (const TechniqueDraws& t : techniques_)
            t.technique->prepare(*gpuScene_, t.draws, variant_);
    } else if (!plan.meshes.empty()) {
        // The changed meshes only, each in its (new) technique; a new instance prepares all
        // of its draws, which are exactly the moved ones.
        for (const TechniqueDraws& t : techniques_) {
            std::vector<uint32_t> subset;
            for (uint32_t d : t.draws)
                if (std::binary_search(plan.meshes.begin(), plan.meshes.end(), d))
                    subset.push_back(d);
            if (!subset.empty()) t.technique->prepare(*gpuScene_, subset, variant_);
        }
    }
    // Decals are placed on their meshes, with their shading constants, when made, and
    // specialized by the frame variant.
    bool targetChanged = plan.transforms;
    for (const Decal& d : gpuScene_->scene().decals)
        targetChanged =
            targetChanged || std::binary_search(plan.meshes.begin(), plan.meshes.end(), d.mesh);
    if (decals_ && (targetChanged || variant_ != variant))
        decals_ = std::make_unique<DecalRenderer>(ctx_, allocator_, samplers_, *gpuScene_,
                                                  variant_, options_.decals);
}

ImageHandle FrameRenderer::addFrame(RenderGraph& graph, VkExtent2D extent, ImageHandle display,
                                    ImageHandle* hdrOut, ImageHandle* depthOut,
                                    FrameShared* sharedOut, std::optional<VkRect2D> visible) {
    NoPipelineCreation noCompiles("FrameRenderer::addFrame"); // prepare() made them all
    const FrameShared shared = beginFrame(graph, extent);
    if (sharedOut) *sharedOut = shared;
    ViewDesc view = mainView(extent);
    view.scissor = visible;
    if (drawsDisplayDirectly()) {
        view.color = display;
        const ViewOutput main = recordView(graph, shared, view);
        if (hdrOut) *hdrOut = {};
        if (depthOut) *depthOut = main.depth;
        return main.color;
    }
    const ViewOutput main = recordView(graph, shared, view);
    if (hdrOut) *hdrOut = main.color;
    if (depthOut) *depthOut = main.depth;
    return tonemap_.record(graph, main.color, gpuScene_->scene().output.exposure, ToneMap::Clamp,
                           display, visible);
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
    if (request.readHdr && drawsDisplayDirectly())
        throw std::logic_error("FrameRenderer::render: no HDR image with direct display output");
    RenderGraph graph;
    ImageHandle hdr, depth;
    std::unique_ptr<Readback> displayReadback, hdrReadback, depthReadback;
    duringStage("building the frame's render graph", [&] {
        ImageHandle display = addFrame(graph, VkExtent2D{out.width, out.height}, {}, &hdr, &depth,
                                       nullptr, request.visible);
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
                                 [&] {
                                     NoPipelineCreation noCompiles("the frame's recording");
                                     return graph.run(ctx_, allocator_, options);
                                 });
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
