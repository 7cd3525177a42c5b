#pragma once
// The normal technique: tangent-space normal mapping. The shading normal is the normal map's
// n_t = normalize(2 rgb - 1) in the surface's frame (T along +u, B along +v, N outward; the
// same Pu, Pv, N as bump, shaders/common/parametric_surfaces.glsl and mesh_frame.glsl), with the
// green channel read in the OpenGL (+Y up the image) or DirectX (+Y down the image) convention; the
// base texture is lit with it (Blinn-Phong with shadows) while the geometry stays the mesh's. The
// map is an image file or derived from the material's height field by a compute pass in the upload
// (passes/normal/normal_map_generator.h), so bump, derived and given normal maps can be compared
// on the same surface (docs/scene.md, "normal").
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/technique.h"

#include <map>
#include <memory>

namespace texel {

// Its material parameters: height, height_scale, height_bias (heightFieldParams, read by the
// derived map), normal_map, normal_green, normal_view.
std::vector<ParamDecl> normalParams();

class NormalTechnique : public Technique {
  public:
    NormalTechnique(Context& ctx, SamplerCache& samplers);
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A variant per (surface, base texture function, view, green convention) in use.
    // prepare() creates it (`create`), record() only looks it up.
    const Pipeline& pipelineFor(const MeshInstance& mesh, const FrameVariant& variant,
                                bool create) const;
    Context& ctx_;
    VkSampler sampler_;
    mutable PipelineVariants<int> pipelines_;
};

} // namespace texel
