#pragma once
// The parallax family: parallax (Kaneko 2001), parallax-limited (Welsh 2004), steep (McGuire
// 2005), pom (Tatarchuk 2006) and relief (Policarpo 2005) mapping — the view ray followed into
// the material's height field (passes/height) in the fragment shader, the surface shaded where
// it meets it. One shader (shaders/parallax/parallax.frag.glsl) whose method, step counts and
// view are specialization constants; one technique object per method, each keeping its
// pipeline variants. The mesh's geometry (outline, depth, shadow cast) stays the mesh's, unless
// parallax_depth writes the hit's depth or parallax_silhouette cuts the sphere's, cylinder's
// or torus's outline to the relief's. Relief's search can instead run down a max-mip quadtree
// (relief_accel = "quadtree", the image passes/parallax/height_max.h derives in the upload,
// bound as "height_max").
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <array>
#include <map>

namespace texel {

enum class ParallaxMethod { Parallax, Limited, Steep, Pom, Relief };

// Its material parameters, declared once for the family: the height field (heightFieldParams),
// parallax_map, normal_map, normal_green, the step counts the method uses, parallax_view.
std::vector<ParamDecl> parallaxParams(ParallaxMethod method);

// Refuses the material keys the shader cannot follow, before any device: a mapping other than
// uv (the view ray is followed in the mesh's uv). The base colour at the hit is the material
// module's with s0's derivatives, any filter.
void checkParallaxMesh(const MeshInstance& mesh);

class ParallaxTechnique : public Technique {
  public:
    ParallaxTechnique(Context& ctx, SamplerCache& samplers, ParallaxMethod method);
    bool writesDisplay() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;
    // The shadow maps get the relief of meshes with parallax_depth or parallax_silhouette (the
    // SHADOW_CASTER variant marches the light's ray), the others' mesh as it is.
    bool recordsOwnShadow() const override { return true; }
    void recordShadow(RenderGraph& graph, ShadowTarget& target, const FrameResources& frame,
                      const GpuScene& scene, std::span<const uint32_t> draws) const override;

  private:
    // Every specialization constant of a variant, in spec-id order, and the material's; the
    // variant's key. (surface, height, unused (was the albedo), view, method, steps, min steps,
    // refine, depth map, lod fade's bits, shadows, normal map, self-shadow, its steps, its
    // softness's bits, depth write, silhouette's surface, relief's acceleration, its quadtree
    // steps).
    struct Key {
        std::array<int32_t, 19> c{};
        MaterialKey material;
        FrameVariant frame;
        auto operator<=>(const Key&) const = default;
    };
    Key keyOf(const MeshInstance& mesh, const FrameVariant& variant) const;
    Pipeline createPipeline(const std::string& heightName, const Key& key) const;
    // A caster: the variant's key (view and shadows 0) and the light's depth bias's bits.
    struct CasterKey {
        std::array<int32_t, 21> c{};
        MaterialKey material;
        auto operator<=>(const CasterKey&) const = default;
    };
    static CasterKey casterKeyOf(const Key& key, float slopeBias, float constantBias);
    Pipeline createCaster(const std::string& heightName, const CasterKey& key) const;
    // One draw's choices, resolved by prepare().
    struct Resolved {
        const Pipeline* pipeline = nullptr;
        // Shadow casters by the light's (slope, constant) depth bias.
        std::map<std::pair<float, float>, const Pipeline*> casters;
        glm::vec2 field{0.0f};    // height_scale, height_bias
        float casterScale = 0.0f; // the height_scale the caster marches with (0: the mesh's)
        MaterialSampling material;
    };
    mutable PipelineVariants<CasterKey> casters_;
    Context& ctx_;
    VkSampler sampler_;
    MaterialSamplers materialSamplers_;
    ParallaxMethod method_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
