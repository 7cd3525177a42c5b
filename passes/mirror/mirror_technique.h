#pragma once
// technique = "mirror" on any planar mesh (a built-in plane, an OBJ or glTF primitive whose
// vertices lie in one plane, within kMirrorPlanarTolerance): a planar mirror by the virtual
// viewpoint, about the plane found from the mesh (engine/mesh/mesh_plane.h). Each
// view it is drawn in records, through FrameResources::recordView, the whole frame (every
// technique's draws, decals, the background) for that view's camera reflected about the
// mirror's plane, with the plane as an oblique near plane (Lengyel), into an offscreen target
// of mirror_resolution times the view's size; the mirror then reads it at its own pixels
// (shaders/mirror/mirror.frag.glsl). Inside such a view (one level deep) a mirror is not drawn.
#include "engine/mesh/mesh_plane.h"
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/technique.h"

#include <map>
#include <optional>

namespace texel {

// Its material parameters: mirror_resolution, mirror_tint.
std::vector<ParamDecl> mirrorParams();

// How far a mirror's vertices may lie from its plane, as a fraction of its size (the diagonal
// of its world bounds): loose enough for coordinates a file rounds to a few digits, tight
// enough that a bent mesh is refused. The picture is the reflection about the fitted plane
// either way (the mirror reads the reflected view at its own pixels).
constexpr float kMirrorPlanarTolerance = 1e-3f;

// The world plane of a mirror draw: `plane` (its mesh's, object space) after `model`. An
// InputError naming `meshName` when the mesh is not planar within kMirrorPlanarTolerance of
// `worldSize` (or has no area), with the measured deviation.
MeshPlane checkMirrorPlane(const MeshPlane& plane, const glm::mat4& model, float worldSize,
                           const std::string& meshName);

// The mirror plane (n, d) of world plane `plane`, dot(n, x) + d = 0, n of unit length pointing
// to the side `eye` is on; nothing when the eye is on the plane.
std::optional<glm::vec4> mirrorPlane(const MeshPlane& plane, glm::vec3 eye);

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
        MeshPlane plane; // object space (the mesh's), placed by the draw's model each frame
    };
    Context& ctx_;
    VkSampler sampler_;
    Pipeline pipeline_;
    mutable ResolvedDraws<Resolved> resolved_;
    // Each mirror mesh's plane (object space), fitted once from its CPU mesh (instanceMesh).
    mutable std::map<const GpuMesh*, MeshPlane> planes_;
};

} // namespace texel
