#pragma once
// The forward pass: draws every mesh of a GpuScene with its base texture and Blinn-Phong
// lighting into an HDR color target with depth. The texture is an image or a function texture
// (function_textures.glsl); its coordinate comes from the material's mapping, computed per
// fragment (uv, planar, cylindrical, spherical, cube, triplanar: mapping.glsl, docs/mapping.md).
// It is the pass later techniques extend or replace.
//
// Filters (material.filter, docs/filtering.md): nearest/bilinear/trilinear/anisotropic are
// samplers; `sat` averages the footprint's bounding box with a summed-area table (Crow 1984)
// that this pass generates once, in the first frame that needs it (a blit of level 0 to a linear
// RGBA32F transient, then passes/sat); `reference` integrates the texture over the pixel's
// exact quadrilateral in the fragment shader (slow).
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "passes/sat/sat_generator.h"

#include <array>
#include <memory>
#include <set>

namespace texel {

constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

class ForwardPass {
  public:
    ForwardPass(Context& ctx, SamplerCache& samplers);

    // Adds the pass; returns the HDR radiance image (transient, cleared to the background).
    // `frame` is a uniform buffer holding FrameUniforms, written by the caller before the run.
    ImageHandle record(RenderGraph& graph, const GpuScene& scene, BufferHandle frame,
                       VkExtent2D extent) const;

  private:
    VkSampler samplerFor(const Material& material) const;
    // Adds the passes filling `sat` from `texture` (level 0): blit to linear RGBA32F, SAT.
    SatGenerator::Result recordSat(RenderGraph& graph, ImageHandle texture, const Image& image,
                                   const GpuSat& sat) const;
    // One pipeline per fragment-shader variant (shaders/common/forward_mesh_frag.glsl).
    struct FilterVariant {
        enum { Samplers = 0, Sat = 1, Reference = 2 };
    };
    static int variantOf(const Material& material);
    const Pipeline& pipelineFor(int variant) const; // created on first use
    Context& ctx_;
    mutable std::array<std::unique_ptr<Pipeline>, 3> pipelines_;
    SamplerCache& samplers_;
    float maxAnisotropy_;
    // Filled on first use; record() is const for the frame loop, the SAT cache is not.
    mutable std::unique_ptr<SatGenerator> satGenerator_;
    mutable std::set<const GpuSat*> generated_;
};

} // namespace texel
