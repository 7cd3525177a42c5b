#pragma once
// Renders frames of a scene: upload (once), then per frame the shared pre-passes (shadow maps),
// one or more views — each the frame's stages (frame_stages.h: background, opaque techniques,
// decals, blended techniques) recorded for one camera into one target — and tonemapping of the
// main view. Used by texel-render, texel-view and the conformance tests, so all see one path.
#include "engine/core/image_data.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/transient_cache.h"
#include "engine/render/gpu_scene.h"
#include "passes/decal/decal_renderer.h"
#include "passes/envmap/background_measurement.h"
#include "passes/frame/frame_stages.h"
#include "passes/frame/view.h"
#include "passes/frame/scene_change.h"
#include "passes/shadow/shadow_pass.h"
#include "passes/technique.h"
#include "passes/tonemap/tonemap_pass.h"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texel {

struct RenderRequest {
    bool readHdr = false;       // also read back the linear HDR image (for EXR output)
    bool timings = false;       // GPU timestamps per pass
    bool submitPerPass = false; // exact per-pass graphics times on lavapipe (see LAVAPIPE.md)
    bool readDepth = false;     // also read back the frame's depth (D32 as float, for tests)
    // Draw only this part of the picture (addFrame's `visible`; tests of texel-view's clip).
    std::optional<VkRect2D> visible;
};

struct RenderResult {
    ImageData display; // 8-bit sRGB RGBA
    ImageData hdr;     // RGBA16F linear, when requested
    ImageData depth;   // one float channel, when requested
    std::vector<PassTiming> timings;
    std::string graphDump; // RenderGraph::dump() of the frame
    std::string graphDot;  // RenderGraph::graphviz() of the frame
};

struct FrameRendererOptions {
    // Measurement only (texel-bench-frame): FrameVariant::uber.
    bool uberShaders = false;
    // Tests only: passes/decal's knobs (detail polygons writing depth, their bias).
    DecalOptions decals;
    // Draw the main view straight into the display format when nothing needs HDR radiance:
    // every technique in use writesDisplay() and is opaque, no decals, no stage added after
    // construction (FrameVariant::display). It saves the HDR target and the tonemap pass, and
    // the picture is the tonemapped one within 1/255 (tests/conformance/direct_display_test).
    // Without it, or when the scene does not qualify, frames render HDR then tonemap. A
    // renderer with it cannot read HDR back (RenderRequest::readHdr): texel-render sets it for
    // PNG output only.
    bool directDisplay = false;
    // Measurement and tests only (texel-bench-peer's quad ablation): how every image colour
    // texture is stored, instead of texel's choice (Auto; engine/render/color_texture_storage.h).
    ColorTextureStorage colorTextureStorage = ColorTextureStorage::Auto;
    // Measurement only (texel-bench-envmap's background ablation): the environment background
    // by the viewport's rays, or cleared first (passes/envmap/background_measurement.h).
    BackgroundMeasurement background;
    // Measurement only (texel-bench-envmap's embm ablation): the mip filter of the environment
    // cube's sampler the frames read; LINEAR (trilinear) is texel's.
    VkSamplerMipmapMode environmentCubeMipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    // Measurement and tests only: FrameVariant::solidLevelZeroWhenMagnified.
    bool solidLevelZeroWhenMagnified = true;
    // Measurement and tests only: FrameVariant::isotropicWhenRound.
    bool isotropicWhenRound = true;
};

// What one FrameRenderer::apply did.
struct ChangeResult {
    SceneChangePlan plan;          // what changed and its cost class
    uint64_t pipelinesCreated = 0; // during the change (specialization constants, techniques)
    uint32_t uploadGraphs = 0;     // image uploads / derivations run (0 or 1)
    double milliseconds = 0;       // wall time of the whole change
};

class MipGenerator;
class EnvironmentMap;
class BackgroundPass;
class TextureSat;
class NormalMapGenerator;
class HeightMaxChain;
class SolidVolumeBaker;
class SpectralFieldSynth;

class FrameRenderer {
  public:
    // `displayFormat` is the format of the tonemapped output (a swapchain's, for a window).
    // Resolves the meshes' techniques (checkTechniques: InputError for unknown ones or their
    // parameters), uploads the scene and creates every pipeline its first frame needs.
    FrameRenderer(Context& ctx, Allocator& allocator, const Scene& scene,
                  VkFormat displayFormat = kDisplayFormat,
                  const FrameRendererOptions& options = {});
    ~FrameRenderer();

    // Live changes, between frames (no frame of this renderer may be in flight: frames read the
    // draws' constants, uniforms and images this rewrites):
    // each "KEY=VALUE" in --set's syntax (engine/scene/scene_overrides.h), applied in order as
    // one batch. The changed scene is checked exactly as loading checks it (the loader's value
    // checks, then checkTechniques) before anything on the device changes: a bad change is an
    // InputError and leaves the renderer as it was (so is one that a technique's prepare()
    // refuses later: the scene before is taken back). Then each part does the least work it needs
    // (SceneChangePlan): camera, lights, exposure, background are values for the next frame (a
    // light's type, direction, position or shadow settings re-plan the shadow maps); a material
    // value rewrites the draw's constants or mapping uniforms; a specialization constant
    // creates that draw's pipeline here, never on a
    // frame's path; an image parameter or texture is uploaded and what derives from it derived
    // again; a mesh's technique moves that draw to the other technique's instance (created and
    // prepared if new). A mesh's shape or file, the mesh count and decals cannot change live.
    ChangeResult apply(const std::vector<std::string>& changes);
    ChangeResult set(const std::string& key, const std::string& value) {
        return apply({key + "=" + value});
    }
    // The same for a whole scene (a reloaded scene file, a technique switch that drops the
    // parameters the new technique does not take): checked with checkTechniques, then the least
    // work each part needs, as above. Its camera replaces camera().
    ChangeResult applyScene(Scene target);

    // Offscreen: renders, reads the display image (and optionally HDR) back.
    RenderResult render(const RenderRequest& request = {});

    // Adds one frame to `graph`: beginFrame, the main camera's view, then tonemap into
    // `display` (a new transient when not valid); with direct display, the view draws into
    // `display` itself. Everything per frame is written by the graph (view uniforms included),
    // so frames may be in flight together.
    // Returns the display image handle and, through `hdr`, the radiance image (invalid with
    // direct display: there is none).
    // `shared` (when given) receives what beginFrame made (texel-view's debug view reads the
    // shadow maps and the scene's images from it).
    // `visible` (when given) is the part of the display that will be seen: something opaque
    // drawn later covers the rest (texel-view's docked panel). The main view and the tonemap
    // draw only there (ViewDesc::scissor), the camera unchanged, so those pixels equal the
    // whole frame's; outside it the display holds the clear colour (or, tonemapped, nothing
    // defined) for the cover to hide.
    struct FrameShared;
    ImageHandle addFrame(RenderGraph& graph, VkExtent2D extent, ImageHandle display = {},
                         ImageHandle* hdr = nullptr, ImageHandle* depth = nullptr,
                         FrameShared* shared = nullptr,
                         std::optional<VkRect2D> visible = std::nullopt);

    // What every view of one frame shares: the scene's resources, the shadow maps (recorded
    // by beginFrame) and the lights' uniforms.
    struct FrameShared {
        SceneResources scene;
        EnvironmentResources environment; // invalid handles when the scene has none
        ImageHandle shadowMaps;
        VkSampler shadowSampler = VK_NULL_HANDLE;
        FrameUniforms lights; // lights and shadow slots; camera fields set per view
        BufferHandle mainUniforms; // the main camera's, also read by the shadow casters
        VkExtent2D mainExtent{};
    };
    // The parts of addFrame, for callers recording other views in the same graph: imports the
    // scene, records the shadow maps, writes the main camera's uniforms (at `extent`'s aspect).
    FrameShared beginFrame(RenderGraph& graph, VkExtent2D extent);
    // The main camera's view of the frame `shared` began.
    ViewDesc mainView(VkExtent2D extent) const;
    // Records the stages for `view` (its own uniforms, its colour target or a new transient, a
    // depth transient); a technique may record further views from inside it
    // (FrameResources::recordView), one level deep.
    ViewOutput recordView(RenderGraph& graph, const FrameShared& shared, const ViewDesc& view,
                          bool nested = false) const;

    // Adds `record` to every view's `stage`, after the entries already there (techniques are
    // entered at construction: opaque ones, decals, blended ones).
    void addStage(FrameStage stage, std::string name, StageRecorder record);

    const GpuScene& gpuScene() const { return *gpuScene_; }
    const EnvironmentMap* environment() const { return environment_.get(); }
    const Camera& camera() const { return camera_; }
    void setCamera(const Camera& camera) { camera_ = camera; }
    const std::shared_ptr<TransientCache>& transients() const { return transients_; }
    // Whether frames draw straight into the display format (FrameRendererOptions::directDisplay
    // and a scene that qualifies).
    bool drawsDisplayDirectly() const { return variant_.display != VK_FORMAT_UNDEFINED; }

  private:
    static void clearColor(RenderGraph& graph, FrameResources& frame);
    void enterTechniqueStages();
    // Gives every draw to the instance of its material's technique, in drawing order (opaque
    // first, in the order meshes name them; blended after), reusing the instances there are
    // and creating the missing ones; returns the created ones' names. Then the shadow casters.
    std::vector<std::string> assignTechniques();
    void planShadowMaps(); // shadowPlan_ and its pipelines, variant_.shadows
    // variant_'s light count and direct display, from the scene and the techniques.
    void fitVariant();
    // Every technique's pipelines (and the decals') for variant_, after it changed.
    void prepareAll();
    // apply()'s device part: `target` (checked) replaces the scene, doing what `plan` says.
    void takeScene(const Scene& target, const SceneChangePlan& plan);
    ChangeResult applyChecked(Scene after, std::chrono::steady_clock::time_point start);
    Context& ctx_;
    Allocator& allocator_;
    SamplerCache samplers_;
    FrameRendererOptions options_;
    // The upload's generators, kept for live changes that upload or derive images.
    std::unique_ptr<MipGenerator> mipGenerator_;
    std::unique_ptr<TextureSat> textureSat_;
    std::unique_ptr<NormalMapGenerator> normalMaps_;
    std::unique_ptr<HeightMaxChain> heightMax_;
    std::unique_ptr<SolidVolumeBaker> solidVolumes_; // solid_eval = "baked"
    std::unique_ptr<SpectralFieldSynth> spectralFields_; // texture = "spectral"
    MipChainRecorder mips_;
    SatRecorder sat_;
    std::vector<DerivedImageRecorder> derived_;
    std::unique_ptr<GpuScene> gpuScene_;
    // The scene's environment (passes/envmap), made once; its background pass when drawn.
    std::unique_ptr<EnvironmentMap> environment_;
    std::unique_ptr<BackgroundPass> background_;
    // The techniques the scene uses, each with the draws it owns, in drawing order (opaque
    // first, in the order meshes name them; blended after).
    struct TechniqueDraws {
        std::string name;
        std::unique_ptr<Technique> technique;
        std::vector<uint32_t> draws;
    };
    std::vector<TechniqueDraws> techniques_;
    std::vector<TechniqueDraws> idle_; // instances a live change left without draws
    std::unique_ptr<DecalRenderer> decals_; // drawn after the opaque techniques
    ShadowPass shadows_;
    ShadowPlan shadowPlan_;
    FrameVariant variant_; // from the shadow plan and the options
    ShadowCasters casters_;
    TonemapPass tonemap_;
    VkFormat displayFormat_;
    bool techniqueStagesEntered_ = false;
    bool stagesAdded_ = false; // a stage was added after construction (it may need HDR)
    Camera camera_;
    std::vector<StageEntry> stages_; // in stage order, then in the order added
    // Frames reuse their transient images instead of re-creating them.
    std::shared_ptr<TransientCache> transients_ = std::make_shared<TransientCache>();
};

} // namespace texel
