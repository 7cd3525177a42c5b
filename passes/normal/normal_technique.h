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
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <map>
#include <memory>

namespace texel {

// Its material parameters: height, height_scale, height_bias (heightFieldParams, read by the
// derived map), normal_map, normal_green, normal_view.
std::vector<ParamDecl> normalParams();
// Refuses a rotated uv (the normal map is read along the mesh's u and v), before any device.
// The base colour is the material module's: any mapping and filter.
void checkNormalMesh(const MeshInstance& mesh);

class NormalTechnique : public Technique {
  public:
    NormalTechnique(Context& ctx, SamplerCache& samplers);
    bool writesDisplay() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;

  private:
    // A variant per (surface, view, green convention, material) in use.
    struct Key {
        int surface = 0, view = 0, green = 0;
        MaterialKey material;
        FrameVariant frame;
        auto operator<=>(const Key&) const = default;
    };
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        MaterialSampling material;
        VkSampler normalSampler = VK_NULL_HANDLE; // trilinear; a glTF map's wrap modes
    };
    Pipeline createPipeline(const Key& key) const;
    Context& ctx_;
    VkSampler sampler_; // a derived normal map's (trilinear, repeat)
    MaterialSamplers materialSamplers_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
