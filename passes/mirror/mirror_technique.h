#pragma once
// technique = "mirror" on the built-in plane: a planar mirror by the virtual viewpoint. Each
// view it is drawn in records, through FrameResources::recordView, the whole frame (every
// technique's draws, decals, the background) for that view's camera reflected about the
// mirror's plane, with the plane as an oblique near plane (Lengyel), into an offscreen target
// of mirror_resolution times the view's size; the mirror then reads it at its own pixels
// (shaders/mirror/mirror.frag.glsl). Inside such a view (one level deep) a mirror is not drawn.
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/technique.h"

#include <optional>

namespace texel {

// Its material parameters: mirror_resolution, mirror_tint.
std::vector<ParamDecl> mirrorParams();
// Refuses a mesh other than the built-in plane (the mirror must be planar).
void checkMirrorMesh(const MeshInstance& mesh);

// The mirror plane (n, d) of a plane draw, dot(n, x) + d = 0, n of unit length pointing to the
// side `eye` is on; nothing when the eye is on the plane.
std::optional<glm::vec4> mirrorPlane(const glm::mat4& model, glm::vec3 eye);

class MirrorTechnique : public Technique {
  public:
    MirrorTechnique(Context& ctx, SamplerCache& samplers);
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    struct Resolved {
        float resolution = 1, tint = 1;
    };
    Context& ctx_;
    VkSampler sampler_;
    Pipeline pipeline_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
