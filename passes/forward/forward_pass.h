#pragma once
// The forward pass: draws every mesh of a GpuScene with its base texture and Blinn-Phong
// lighting into an HDR color target with depth. The texture is an image or a function texture
// (function_textures.glsl); its coordinate comes from the material's mapping, computed per
// fragment (uv, planar, cylindrical, spherical, cube, triplanar: mapping.glsl, docs/mapping.md).
// It is the pass later techniques extend or replace.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"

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
    Pipeline pipeline_;
    SamplerCache& samplers_;
    float maxAnisotropy_;
};

} // namespace texel
