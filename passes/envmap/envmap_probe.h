#pragma once
// The envmap draws that reflect a cube "probe" rather than the distant environment alone
// (technique "envmap" hands them here; docs/environment.md, "Dynamic and parallax-corrected
// cube maps"):
//  - dynamic = true: every frame, the scene without the mesh is rendered from the mesh's centre
//    into the six faces of a cube map (six views of the frame, FrameResources::recordView, the
//    mesh hidden), its mips made (and, for roughness > 0, its GGX-prefiltered levels), and the
//    mesh reflects that cube: it shows the objects beside it, which a distant environment
//    cannot. Inside another view (one level deep) the mesh reflects the scene's environment.
//  - env_box = true: parallax correction by box projection (beyond the lecture; Bjorke 2004,
//    GPU Gems ch. 19; Lagarde 2012): the reflected ray R from the surface point P is followed to
//    where it leaves the world-space box [env_box_min, env_box_max], and the cube is looked up
//    along that exit point minus the cube's capture centre (the mesh's centre for a dynamic
//    cube, the world origin for the scene's environment), so geometry near the box's walls
//    lands where the ray meets it, not where it would be if infinitely far.
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "passes/envmap/env_reflection.h"
#include "passes/frame/frame_resources.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/mipgen/mip_generator.h"
#include "passes/technique.h"

#include <compare>
#include <memory>
#include <set>

namespace texel {

// The parameters envmap adds for probes: dynamic, dynamic_resolution, env_box and the box's
// corners (env_box_min_x .. env_box_max_z).
std::vector<ParamDecl> envmapProbeParams();
// Whether a checked envmap material is drawn by EnvmapProbes (dynamic or env_box).
bool isEnvmapProbe(const Material& material);

// The view of layer `layer` of a cube map in texel's convention (environment.glsl: a world
// direction d is looked up at (d.x, d.y, -d.z), so layer 4 holds world -Z): Vulkan's face view
// (cubeFaceView, the spec's table) composed with the reflection z -> 2 centre.z - z, so texel
// (s, t) of the layer holds the world direction the sampler finds there. Not mirrored (the two
// reflections cancel): it renders with the usual front faces.
ViewCamera cubeLayerView(glm::vec3 centre, int layer, float near, float far);

// The probe's uniforms (binding 11, shaders/envmap/envmap_probe.frag.glsl), std140.
struct ProbeUniforms {
    glm::vec4 boxMin{0.0f}, boxMax{0.0f}; // the parallax-correction box, world space
    glm::vec4 centre{0.0f};               // xyz the cube's capture centre, world space
};
constexpr uint32_t kProbeBinding = 11;
// GGX samples per texel of a dynamic cube's prefiltered levels (the scene's environment, made
// once, takes 128): filtered importance sampling keeps few samples smooth, and it runs each
// frame.
constexpr uint32_t kDynamicPrefilterSamples = 32;

class EnvmapProbes {
  public:
    EnvmapProbes(Context& ctx, SamplerCache& samplers);
    ~EnvmapProbes();
    // Creates the pipelines of draw i (its own and, for a dynamic one, the fallback inside
    // other views) and the cube's mip and prefilter pipelines.
    void prepare(const GpuScene& scene, uint32_t draw, const FrameVariant& variant) const;
    // Draw i is no probe (any more): a live change made it a plain envmap draw.
    void forget(uint32_t draw) const { owned_.erase(draw); }
    // Whether prepare() took draw i (record() splits the technique's draws by it).
    bool owns(uint32_t draw) const { return owned_.count(draw) != 0; }
    // Records the cubes of the dynamic draws (in a view that may record views) and draws them.
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const;

  private:
    struct Key {
        EnvReflectionKey env; // env_reflection.inc's choices; the lookup is the cube
        bool dynamic = false, box = false;
        MaterialKey material;
        FrameVariant variant;
        auto operator<=>(const Key&) const = default;
    };
    struct Resolved {
        const Pipeline* pipeline = nullptr; // reads the dynamic cube (or the environment)
        const Pipeline* nested = nullptr;   // a dynamic draw inside another view: the environment
        MaterialSampling material;
        glm::vec4 params{0}; // x f0, y env_mix, z roughness
        uint32_t size = 0;   // the dynamic cube's face size; 0 = not dynamic
        bool box = false;
        glm::vec3 boxMin{0.0f}, boxMax{0.0f};
    };
    Pipeline createPipeline(const Key& key) const;
    // The dynamic cube of draw i seen from its centre this frame, sampled-ready: views, mips,
    // and the prefiltered levels when `rough` (returned through `prefiltered`).
    ImageHandle recordCube(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                           uint32_t draw, const Resolved& r, ImageHandle* prefiltered) const;
    ImageDesc cubeDesc(uint32_t size, const FrameVariant& variant) const;
    Context& ctx_;
    VkSampler sampler_;
    MaterialSamplers materialSamplers_;
    std::unique_ptr<MipGenerator> mips_;
    Pipeline prefilter_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
    mutable std::set<uint32_t> owned_;
};

} // namespace texel
