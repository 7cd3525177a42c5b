#pragma once
// The displacement technique (the lecture's "几何纹理" and "GPU Displacement map"): the built-in
// plane, sphere or torus really moved F(u, v) along its normal, P~ = P + F N, with the same
// height fields, F and shading normal as the bump technique (N~ = Pu x Pv + Fu (N x Pv) +
// Fv (Pu x N)) — but silhouettes, depth and shadows change too. Two ways to make the dense
// geometry (displacement_path):
//  - tessellation: a grid of quad patches over (u, v), each edge's level from its projected
//    length (tess_edge_pixels per triangle edge) or from how far flat triangles would stray
//    from the displaced surface on screen (tess_error_pixels), culled against the frustum and, on
//    closed shapes, when back-facing even after displacement
//    (shaders/displacement/displace.tesc.glsl);
//  - vertex: a vertex_grid x vertex_grid grid of cells generated in the vertex shader, which
//    displaces each vertex (the lecture's vertex texturing).
// Both evaluate the exact shape at each vertex's (u, v) (shaders/common/displaced_surface.glsl),
// so the mesh's own triangles are not used. A device without tessellation shaders draws the
// vertex path (one notice on stderr). Its depth-only variant draws the shadow maps.
#include "engine/render/pipeline.h"
#include "passes/bump/bump_technique.h"
#include "passes/displacement/patch_batches.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <map>
#include <memory>
#include <string>

namespace texel {

// height, height_scale, height_bias (the bump technique's declarations), displacement_path,
// tess_edge_pixels, tess_error_pixels, tess_max_level, tess_uniform_level, tess_patches,
// vertex_grid, displacement_cull, displacement_wireframe, displacement_view.
std::vector<ParamDecl> displacementParams();
// Refuses what the technique cannot draw, before any device: a shape other than the built-in
// plane, sphere or torus. The base colour is the material module's: any mapping and filter
// (from the displaced point and normal).
void checkDisplacementMesh(const MeshInstance& mesh);

// Its own bindings (after the material module's 1-5): the height image, read where vertices
// are made and by the fragment shader; CAPTURE's storage buffer (tests).
constexpr uint32_t kDisplacementHeightBinding = 6, kDisplacementCaptureBinding = 7;
// The control shader's min-max chain of the height image (range levels, height_range.h).
constexpr uint32_t kDisplacementRangeBinding = 8;
// What the stages that make vertices read (the frame's uniforms, the Mapping uniform, a solid
// height's volume, the height image, the min-max chain), for every graphics stage: the shadow
// caster's whole layout (the capture test's, with its buffer).
std::vector<DescriptorBinding> displacementVertexBindings();

// DrawConstants and the technique's vec4: x height_scale, y height_bias, z the focal length
// in pixels over the target, tess_edge_pixels (edge level = world length * z / distance) or
// tess_error_pixels (level = sqrt(world error * z / distance)), w the shadow layer in a shadow
// pass.
using DisplacementConstants = BumpConstants;

class DisplacementTechnique : public Technique {
  public:
    DisplacementTechnique(Context& ctx, SamplerCache& samplers);
    bool writesDisplay() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;
    bool recordsOwnShadow() const override { return true; }
    void recordShadow(RenderGraph& graph, ShadowTarget& target, const FrameResources& frame,
                      const GpuScene& scene, std::span<const uint32_t> draws) const override;

    // What one draw is made of; the key of its pipelines.
    struct Shape {
        bool tessellated = true;
        int surface = 1, height = 1, view = 0;
        MaterialKey material;
        int grid = 16; // patches or vertex cells per side
        float maxLevel = 64, uniformLevel = 0;
        bool cull = true, cullBack = false, wireframe = false;
        bool errorLevels = false; // levels from screen-space error (tess_error_pixels)
        // height = "solid": the material module's TEXEL_SOLID_* of its texture (BAKED with its
        // flags for texture spectral3d's volume, read at binding 5 where the vertices are made)
        int solidKind = 0;
        bool rangeLevels = false; // error levels bounded by the height image's min-max chain
        auto operator<=>(const Shape&) const = default;
    };
    Shape shapeOf(const MeshInstance& mesh) const;
    // Vertices of `shape` (patches, or 6 per cell).
    static uint32_t vertexCount(const Shape& shape);
    // The draws `shape` is drawn in: consecutive vertex ranges, each within what lavapipe's
    // tessellator can index (patch_batches.h); the vertex path in one.
    std::vector<PatchBatch> batchesOf(const Shape& shape) const;
    // The shaders' specialization constants for `shape` (`view`: displace.frag.glsl's VIEW).
    static void specialize(SpecializationConstants& constants, const Shape& shape, int view,
                           bool shadow);
    // The push constants of `draw` in a frame of `extent` (shadowLayer: in a shadow pass).
    static DisplacementConstants constantsOf(const GpuDraw& draw, VkExtent2D extent,
                                             float shadowLayer);

  private:
    enum class Kind { Surface, Wireframe, Shadow };
    struct Key {
        Shape shape;
        Kind kind;
        FrameVariant frame;
        float slopeBias, constantBias;
        auto operator<=>(const Key&) const = default;
    };
    const Pipeline& preparePipeline(const Key& key) const; // in prepare()
    Pipeline createPipeline(const Key& key) const;
    // One draw's choices, resolved by prepare().
    struct Resolved {
        Shape shape;
        const Pipeline* surface = nullptr;
        const Pipeline* wireframe = nullptr; // null without the wireframe
        // Shadow casters by the light's (slope, constant) depth bias.
        std::map<std::pair<float, float>, const Pipeline*> shadow;
        std::vector<PatchBatch> batches;
        glm::vec2 field{0.0f};  // height_scale, height_bias
        double levelTarget = 8; // tess_error_pixels if > 0, else tess_edge_pixels
        MaterialSampling material;
    };
    static DisplacementConstants constantsFrom(const DrawConstants& draw, const Resolved& r,
                                               VkExtent2D extent, float shadowLayer);
    static void resolveNumbers(const TechniqueParams& p, Resolved& r);
    Context& ctx_;
    VkSampler sampler_;
    MaterialSamplers materialSamplers_;
    mutable ResolvedDraws<Resolved> resolved_;
    uint32_t deviceMaxLevel_ = 64;
    mutable bool noticed_ = false;
    mutable PipelineVariants<Key> pipelines_;
};

} // namespace texel
