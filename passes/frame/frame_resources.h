#pragma once
// The typed resources of one frame, owned by FrameRenderer and handed to every technique (the
// blackboard of STYLE.md point 15): a technique reads what it needs from here and draws into
// `hdr` and `depth`, storing the versions its passes return back, so the graph orders the
// techniques by these accesses rather than by the order of calls.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"

#include <glm/glm.hpp>

namespace texel {

constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Every lit technique binds the shadow maps here (shaders/common/lighting.glsl), so its own
// bindings can be 1..14 whatever lighting needs.
constexpr uint32_t kShadowMapsBinding = 15;
inline DescriptorBinding shadowMapsBinding() {
    return {kShadowMapsBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
            VK_SHADER_STAGE_FRAGMENT_BIT};
}

struct FrameResources {
    VkExtent2D extent{};
    BufferHandle uniforms; // FrameUniforms: camera, lights, shadow matrices (frame_data.h)
    ImageHandle hdr;       // linear HDR radiance, kHdrFormat
    ImageHandle depth;     // kDepthFormat
    // Depth 2D array, one layer per shadowed light (FrameUniforms::shadow), read with a
    // comparison sampler; a cleared 1-layer map when no light casts shadows.
    ImageHandle shadowMaps;
    VkSampler shadowSampler = VK_NULL_HANDLE;
    SceneResources scene; // the GpuScene's buffers and images, imported once
    glm::vec3 background{0.0f};

    // The first pass to draw into hdr (depth) clears it to the background (far), the rest
    // load what the earlier ones drew.
    AttachmentLoad colorLoad() {
        if (colorCleared_) return AttachmentLoad::load();
        colorCleared_ = true;
        return AttachmentLoad::clearColor(background.r, background.g, background.b, 1.0f);
    }
    AttachmentLoad depthLoad() {
        if (depthCleared_) return AttachmentLoad::load();
        depthCleared_ = true;
        return AttachmentLoad::clearDepth(1.0f);
    }
    bool drawn() const { return colorCleared_; }

  private:
    bool colorCleared_ = false, depthCleared_ = false;
};

} // namespace texel
