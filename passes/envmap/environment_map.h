#pragma once
// The scene's environment on the GPU, made once when the renderer is made (docs/environment.md):
// a cube (RGBA16F, full mip chain), and two 2D maps of it with mips, the lat-long map (the
// file itself when it was one, else made from the cube) and the sphere map (made from the
// cube), each by compute; the mips by the upload's MipChainRecorder (passes/mipgen's box
// chain), and a roughness-prefiltered cube (a GGX lobe per level, importance-sampled:
// shaders/envmap/prefilter_ggx.comp.glsl). Every view's FrameResources::environment holds their
// handles.
#include "engine/render/pipeline.h"
#include "engine/render/upload.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/environment.h"
#include "passes/frame/frame_resources.h"

namespace texel {

// Where a pass binds the environment (shaders/common/environment.glsl with
// TEXEL_ENVIRONMENT_BINDINGS): uniforms, cube, lat-long map, sphere map, in the technique's own
// range 6-14 (docs/architecture.md, the material module's table), and the roughness-
// prefiltered cube. A technique with bindings of its own moves them (embm: 8-12, after bump's 6
// and 7).
constexpr uint32_t kEnvironmentBinding = 6;
constexpr uint32_t kEnvironmentBindingCount = 5;
// Levels of the prefiltered cube at most (fewer for faces under 256^2: none smaller than 8^2):
// level k is the GGX lobe of roughness k / (levels - 1).
constexpr uint32_t kPrefilteredLevels = 6;
// GGX samples per texel of each prefiltered level.
constexpr uint32_t kPrefilterSamples = 128;
// The five bindings from `base` (the shader's TEXEL_ENVIRONMENT_BINDING), read by `stages`.
std::vector<DescriptorBinding>
environmentDescriptorBindings(VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT,
                              uint32_t base = kEnvironmentBinding);
// In a pass's setup: reads the environment's uniforms and images (in the fragment stage).
void readEnvironment(PassBuilder& b, const EnvironmentResources& env);
// In a pass's execute: the five descriptor writes; the infos live in this object.
struct EnvironmentWrites {
    VkDescriptorImageInfo images[kEnvironmentBindingCount - 1];
    VkDescriptorBufferInfo buffer;
    VkWriteDescriptorSet writes[kEnvironmentBindingCount];
    EnvironmentWrites(const PassResources& res, const EnvironmentResources& env);
    EnvironmentWrites(const EnvironmentWrites&) = delete; // the writes point into it
};

// std140, binding kEnvironmentBinding of the passes that read the environment
// (shaders/common/environment.glsl's EnvironmentUniforms).
struct EnvironmentUniforms {
    glm::vec4 rotation{1, 0, 0, 0}; // cos, sin of the rotation about +y
    glm::vec4 params{1, 0, 0, 0};   // x intensity, y the cube's mip count, z the prefiltered
                                    // cube's last level
};

class EnvironmentMap {
  public:
    // Decodes the environment's files (InputError naming a bad one), runs the upload graphs.
    // `frameCubeMip`: the mip filter of the cube sampler the frames read
    // (EnvironmentResources::cubeSampler; FrameRendererOptions::environmentCubeMipmapMode):
    // LINEAR (trilinear) is texel's, another is for measurement only.
    EnvironmentMap(Context& ctx, Allocator& allocator, SamplerCache& samplers,
                   const Environment& env, const MipChainRecorder& mips,
                   VkSamplerMipmapMode frameCubeMip);
    EnvironmentMap(const EnvironmentMap&) = delete;
    EnvironmentMap& operator=(const EnvironmentMap&) = delete;

    // Imports the images and the uniforms into a frame's graph, in their sampled state.
    EnvironmentResources import(RenderGraph& graph) const;

    const Image& cube() const { return cube_; }
    const Image& latLong() const { return latLong_; }
    const Image& sphereMap() const { return sphereMap_; }
    const Image& prefiltered() const { return prefiltered_; }
    const Environment& environment() const { return env_; }
    // The GPU time of each pass that made the cube, maps, mips and prefiltered levels from the
    // uploaded texels (lat-long -> cube, its mips, ..., GGX level k), for the benchmarks.
    const std::vector<PassTiming>& makeTimings() const { return makeTimings_; }

  private:
    Environment env_;
    Image cube_, latLong_, sphereMap_, prefiltered_;
    Buffer uniforms_;
    EnvironmentUniforms uniformValues_; // what uniforms_ holds
    VkSampler cubeSampler_ = VK_NULL_HANDLE, mapSampler_ = VK_NULL_HANDLE;
    VkSampler frameCubeSampler_ = VK_NULL_HANDLE; // cubeSampler_ with the frames' mip filter
    std::vector<PassTiming> makeTimings_;
};

} // namespace texel
