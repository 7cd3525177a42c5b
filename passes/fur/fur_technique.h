#pragma once
// The fur technique (issue 21; the lecture's "体纹理绘制方法", "基于shells的绘制策略",
// "毛发绘制"; Lengyel, Praun, Finkelstein & Hoppe 2001): a volume of hair strands over the
// mesh, drawn as the base surface and then `shells` concentric shells in one instanced draw
// (instance = shell), each the surface moved along its normal to its height and bent by
// gravity, its coverage from a strand density function over (u, v, height)
// (shaders/fur/strands.inc) and its colour lit by Kajiya-Kay along the strand.
// Order: the base surface first (opaque, writing depth), then every mesh's shells from the
// inside out, alpha-blended ("over"), depth-tested and not writing depth: a shell is never
// hidden by the shells below it, and blending in that order (instances rasterize in order)
// composites each pixel's shells back to front when seen from outside the fur. Shells are
// back-face culled, so a pixel gets the near side of the fur only.
// Fins (fur_fins) follow the shells: a quad of side-on strands on each edge near the silhouette,
// made by a geometry shader (fin.geom.glsl), so the outline stays furry where shells thin out.
// It draws in the Blended stage and casts its own shadow: the base and the shells,
// alpha-tested, in one instanced depth-only draw, so the fur's outline shows in the shadow.
#include "engine/render/frame_data.h"
#include "engine/render/pipeline.h"
#include "passes/frame/pipeline_variants.h"
#include "passes/frame/resolved_draws.h"
#include "passes/material/surface_material.h"
#include "passes/technique.h"

#include <map>
#include <utility>

namespace texel {

// shells, fur_length, fur_density, fur_thickness, fur_taper, fur_length_variation,
// fur_gravity, fur_gravity_exponent, fur_ao, fur_self_shadow, fur_length_map,
// fur_coordinates, fur_shading, fur_shadow_filter, fur_shadow_shells, fur_fins,
// fur_fin_opacity, fur_lod_distance, fur_lod_min_shells, fur_single_shell.
std::vector<ParamDecl> furParams();
// fur_single_shell must name one of the mesh's shells.
void checkFurMesh(const MeshInstance& mesh);

// Its own binding (after the material module's 1-5): the length map, read by the fragments.
constexpr uint32_t kFurLengthMapBinding = 6;

// DrawConstants and fur.vert.glsl's technique vec4: x fur_length, y shells, z fur_gravity,
// w the draw's first shell (0 = the base surface). Level of detail puts N / N' in shading.w (the
// shells' opacity exponent); a shadow pass puts its layer in shading.w and its shell stride in
// color.w (neither is read there otherwise).
struct FurConstants {
    DrawConstants draw;
    glm::vec4 fur;
};
static_assert(sizeof(FurConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

// The strand function's numbers (strands.inc), as the shaders take them.
struct FurStrands {
    int density = 64;
    float thickness = 0.7f, taper = 0.8f, lengthVariation = 0.3f;
    int lengthMap = 0;   // LENGTH_MAP: 0 none, 1 image, 2 patches
    int coordinates = 0; // COORDINATES: 0 uv, 1 object (box projection)
    auto operator<=>(const FurStrands&) const = default;
    static FurStrands of(const TechniqueParams& p);
};

class FurTechnique : public Technique {
  public:
    FurTechnique(Context& ctx, SamplerCache& samplers);
    bool blended() const override { return true; }
    bool castsShadows() const override { return true; }
    bool recordsOwnShadow() const override { return true; }
    void prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                 const FrameVariant& variant) const override;
    void record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                std::span<const uint32_t> draws) const override;
    void recordShadow(RenderGraph& graph, ShadowTarget& target, const FrameResources& frame,
                      const GpuScene& scene, std::span<const uint32_t> draws) const override;
    // Pipelines made so far (tests: per-draw choices are variants).
    size_t pipelineCount() const { return pipelines_.size(); }

  private:
    enum class Kind { Base, Shells, Caster, Fins };
    // Every specialization constant of a fur pipeline, and what its state depends on.
    struct Key {
        Kind kind;
        FurStrands strands;
        float ao = 0, selfShadow = 0, gravityExponent = 2;
        int shading = 0;                       // kajiya_kay.inc's SHADING: 0 vertex, 1 pixel
        int shadowFilter = 0;                  // fur.frag.glsl's SHADOW_FILTER: 0 single, 1 pcf
        float finOpacity = 0;                  // Fins: fin.geom.glsl's FIN_OPACITY
        MaterialKey material;                  // Base, Shells
        bool shadows = false;                  // Base, Shells: FrameVariant::shadows
        int lights = -1;                       // Base, Shells, Fins: FrameVariant::lights
        bool lod = false;                      // Shells: fur.frag.glsl's LOD
        float slopeBias = 0, constantBias = 0; // Caster
        auto operator<=>(const Key&) const = default;
    };
    Pipeline createPipeline(const Key& key) const;
    struct Resolved {
        const Pipeline* base = nullptr; // null when one shell is drawn alone
        const Pipeline* shells = nullptr;
        const Pipeline* fins = nullptr; // null without fins (or with one shell alone)
        std::map<std::pair<float, float>, const Pipeline*> casters; // by (slope, constant) bias
        glm::vec4 fur{0.0f};                                        // FurConstants::fur
        uint32_t shellDraws = 1;                                    // instances of the shell draw
        int casterStride = 1;                    // the shadow maps take every casterStride-th shell
        float lodDistance = 0, lodMinShells = 1; // fur_lod_distance (0: off), fur_lod_min_shells
        MaterialSampling material;
    };
    Context& ctx_;
    VkSampler sampler_;
    MaterialSamplers materialSamplers_;
    mutable PipelineVariants<Key> pipelines_;
    mutable ResolvedDraws<Resolved> resolved_;
};

} // namespace texel
