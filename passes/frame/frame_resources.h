#pragma once
// The typed resources of one frame, owned by FrameRenderer and handed to every technique (the
// blackboard of STYLE.md point 15): a technique reads what it needs from here and draws into
// `hdr` and `depth`, storing the versions its passes return back, so the graph orders the
// techniques by these accesses rather than by the order of calls.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"

#include <compare>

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

// Pipeline choices that hold for every frame of a scene, which lit techniques turn into
// specialization constants: FrameRenderer fixes them before Technique::prepare (which creates
// the pipelines) and copies them into every FrameResources (so record() picks the same ones).
struct FrameVariant {
    // Some light has a shadow map. False compiles lighting.glsl's PCF loop out
    // (specializeLighting); the picture is the same, as no light's slot names a layer then.
    bool shadows = true;
    // Measurement only (texel-bench-frame): the forward shader reads its per-draw choices from
    // uniforms and branches on them at run time (its UBER constant) instead of one pipeline per
    // combination of choices.
    bool uber = false;
    auto operator<=>(const FrameVariant&) const = default;
};

// lighting.glsl's TEXEL_SHADOWS; ids below it are the techniques' own.
constexpr uint32_t kShadowsConstantId = 64;
inline void specializeLighting(SpecializationConstants& constants, const FrameVariant& variant) {
    constants.set(kShadowsConstantId, variant.shadows);
}

struct FrameResources {
    VkExtent2D extent{};
    FrameVariant variant;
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
