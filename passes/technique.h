#pragma once
// A surface technique draws the meshes whose material names it into the frame's shared HDR
// colour and depth targets (FrameResources). Techniques are selected per mesh
// (`mesh.N.material.technique`, default the scene's `technique` / `--technique`), declare their
// own material parameters, and this registry is the single list of them.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/technique_params.h"
#include "passes/frame/frame_resources.h"

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace texel {

// One light's layer of the frame's shadow maps, for a technique's own depth-only pass.
struct ShadowTarget {
    // The shadow maps' current version; a pass writing it stores the new version here. Valid
    // during recordShadow() only: capture the handle's value, not this pointer, in an execute.
    ImageHandle* map;
    uint32_t layer = 0;   // the light's layer
    glm::mat4 viewProj{}; // world -> the light's clip space
    VkExtent2D extent{};
    float slopeBias = 0.0f, constantBias = 0.0f; // the light's depth bias (DepthBias)
};

class Technique {
  public:
    virtual ~Technique() = default;
    // Blended techniques draw after every opaque one (FrameStage::Blended).
    virtual bool blended() const { return false; }
    // Whether its draws cast shadows (as meshes, or by recordShadow when recordsOwnShadow):
    // opaque techniques do; a blended one (fur's shells) says so itself.
    virtual bool castsShadows() const { return !blended(); }
    // Whether a draw of this material is recorded in the Blended stage (sorted back to front
    // with the other blended draws of its technique) rather than the Opaque one: by default the
    // technique's blended(); forward decides per material (alpha_mode = blend).
    virtual bool drawsBlended(const Material& /*material*/) const { return blended(); }
    // Its colour pipelines come from surfacePipelineDesc and its fragment shaders end in
    // frame.glsl's frameOutput, so it can draw straight into an 8-bit display target
    // (FrameVariant::display) when the frame has no use for HDR. Opaque techniques only.
    virtual bool writesDisplay() const { return false; }
    // Creates the pipeline variants `draws` need, so no pipeline is compiled on a frame's path.
    // `variant` is what every FrameResources::variant of this scene will say.
    virtual void prepare(const GpuScene& /*scene*/, std::span<const uint32_t> /*draws*/,
                         const FrameVariant& /*variant*/) const {}
    // Adds the passes drawing `draws` (indices into scene.draws()) into frame.hdr/frame.depth;
    // each pass takes frame.colorLoad()/depthLoad() and stores the versions it writes back.
    virtual void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                        std::span<const uint32_t> draws) const = 0;
    // A technique whose geometry differs from its mesh (displaced, shells, relief depth) draws
    // its own depth-only variant into `target` (loading the layer); false = the shadow pass
    // draws the mesh as it is.
    virtual bool recordsOwnShadow() const { return false; }
    virtual void recordShadow(RenderGraph& /*graph*/, ShadowTarget& /*target*/,
                              const FrameResources& /*frame*/, const GpuScene& /*scene*/,
                              std::span<const uint32_t> /*draws*/) const {}
};

struct TechniqueInfo {
    std::string name;
    std::string description;
    std::vector<ParamDecl> params; // its material parameters (docs/scene.md lists them)
    std::function<std::unique_ptr<Technique>(Context&, SamplerCache&)> create;
    // Optional: refuses (InputError, without the mesh's name) a mesh whose other material keys
    // the technique cannot draw, before any device exists; its parameters are checked by then.
    std::function<void(const MeshInstance&)> checkMesh;
};

const std::vector<TechniqueInfo>& techniques();
// Adds a technique defined outside passes/technique.cpp (tests' own techniques); its name must
// be new. Not thread-safe: register before any scene is checked.
void registerTechnique(TechniqueInfo info);
// InputError naming the technique and listing the known ones.
const TechniqueInfo& findTechnique(const std::string& name);

// Resolves each mesh's technique (its material's, else the scene's), checks that it exists and
// that the material's technique parameters are the ones it declares, and fills in their
// defaults, then runs the technique's checkMesh and the work budgets computed from the scene
// (a displaced mesh's tessellated triangles per frame, kMaxTessellatedTriangles; a parallax-family
// mesh's height-field samples per frame, kMaxParallaxSamples). One
// InputError line naming the mesh and key otherwise.
void checkTechniques(Scene& scene);

// The most triangles the displacement technique's tessellation may generate for one mesh per
// frame (README, "Input limits"): 256 x 256 patches at uniform level 64, 537 M, took 80 s.
inline constexpr uint64_t kMaxTessellatedTriangles = uint64_t(1) << 24;

// The most height-field samples a parallax-family mesh's fragments may take per frame
// (README, "Input limits"): every pixel of the frame times the method's steps and each light's
// shadow steps, plus its shadow casters'. 2560x1440 with every step count at its largest and
// one light (1.95 G) took 1.4 s; 2^34 is about 12 s of lavapipe at that rate.
inline constexpr uint64_t kMaxParallaxSamples = uint64_t(1) << 34;

} // namespace texel
