#pragma once
// Shadow maps: for every light with `shadow = true`, a depth-only graph pass renders the scene
// from the light into its layer of one 2D-array depth image, which every opaque technique then
// reads with PCF (shaders/common/lighting.glsl). Recorded once per frame by FrameRenderer, for
// all techniques: meshes are drawn as they are, except by techniques that record their own
// depth-only variant (Technique::recordsOwnShadow).
//
// Directional lights: one orthographic layer; point lights: six perspective layers, the cube's
// faces; both fitted to the scene's world bounds (shadow_fit.h).
// Depth bias is slope-scaled (shadow_slope_bias, shadow_constant_bias per light), applied by
// the rasterizer while the map is rendered.
#include "engine/render/frame_data.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "passes/technique.h"

#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace texel {

// Which lights cast shadows, in which layer, seen how; fixed for a scene.
struct ShadowPlan {
    struct Caster {
        int light;                   // index in Scene::lights
        bool point;                  // six layers (cube faces) instead of one
        uint32_t firstLayer;         // in the shadow-map array
        std::vector<glm::mat4> faces; // per layer: world -> clip space
        float slopeBias, constantBias;
        uint32_t pcf; // kernel width
    };
    std::vector<Caster> casters; // one per shadowed light, in light order
    uint32_t layerCount = 0;
    uint32_t size = 1; // texels per side of every layer: the largest shadow_map_size
    bool empty() const { return casters.empty(); }
};

ShadowPlan planShadows(const Scene& scene, const Bounds& worldBounds);

// Writes the plan into the frame uniforms' shadow slots.
void applyShadowPlan(const ShadowPlan& plan, FrameUniforms& uniforms);

// A technique and the draws it owns, for the techniques that draw their own shadow casters.
struct ShadowCasters {
    std::vector<uint32_t> meshDraws; // drawn as they are
    std::vector<std::pair<const Technique*, std::vector<uint32_t>>> own;
};

class ShadowPass {
  public:
    ShadowPass(Context& ctx, SamplerCache& samplers);
    // Creates the depth-only pipelines the plan needs; for an empty plan, the cleared 1x1 layer
    // every frame then binds (made and cleared once, here).
    void prepare(const ShadowPlan& plan, Allocator& allocator) const;
    // Sets frame.shadowMaps (and its sampler): the plan's maps, or the cleared 1x1 layer when
    // the plan is empty (so shaders bind the same resources either way, with no pass a frame).
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                const ShadowPlan& plan, const ShadowCasters& casters) const;

  private:
    // Creates the pipeline for a depth bias (prepare only).
    const Pipeline& pipelineFor(float slope, float constant) const;
    // The prepared pipeline; an Error if prepare() did not create it (never a compile while
    // a frame is recorded).
    const Pipeline& preparedFor(float slope, float constant) const;
    Context& ctx_;
    VkSampler sampler_;
    mutable std::map<std::pair<float, float>, std::unique_ptr<Pipeline>> pipelines_;
    mutable std::unique_ptr<Image> noShadows_; // the empty plan's map, depth 1, sampled state
};

} // namespace texel
