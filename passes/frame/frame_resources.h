#pragma once
// The typed resources of one view of a frame, owned by FrameRenderer and handed to every
// technique (the blackboard of STYLE.md point 15): a technique reads what it needs from here and
// draws into `hdr` and `depth`, storing the versions its passes return back, so the graph orders
// the techniques by these accesses rather than by the order of calls. The main camera's view and
// every extra view (passes/frame/view.h) get one each; the shadow maps and the scene's
// resources are the frame's, shared by all its views.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "passes/frame/view.h"

#include <compare>
#include <span>
#include <string>
#include <vector>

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
// A technique's pipeline key holds the whole variant besides its own choices.
struct FrameVariant {
    // Some light has a shadow map. False compiles lighting.glsl's PCF loop out
    // (specializeLighting); the picture is the same, as no light's slot names a layer then.
    bool shadows = true;
    // Measurement only (texel-bench-frame): the forward shader reads its per-draw choices from
    // uniforms and branches on them at run time (its UBER constant) instead of one pipeline per
    // combination of choices.
    bool uber = false;
    // The scene's light count, so lighting.glsl's loop over the lights has a constant bound
    // (llvmpipe unrolls it and drops the empty slots); -1: the loop reads FrameUniforms' count.
    int32_t lights = -1;
    // Which of those lights are point lights (bit i: scene light i), so lighting.glsl's
    // unrolled loop runs only each light's own kind of code; -1: read from the uniforms.
    int32_t pointLights = -1;
    // Which of those lights' colours (colour * intensity) are grey, r = g = b (bit i: light i),
    // lighting.glsl's TEXEL_GREY_LIGHTS: read as .rrr, so a grey material's channels are one
    // computation (the same picture). A colour edit that makes a grey light coloured, or back,
    // makes the lit pipelines again (as a light appended does).
    int32_t greyLights = 0;
    // Direct display output (FrameRendererOptions::directDisplay): when not UNDEFINED, the
    // view's colour target is this 8-bit sRGB format and every surface shader writes
    // clamp(radiance * exposure) itself (frame.glsl's frameOutput, the exposure from
    // FrameUniforms::display), which is what the separate tonemap pass would have made of the
    // HDR image; no HDR image and no tonemap pass then.
    VkFormat display = VK_FORMAT_UNDEFINED;
    // A baked solid texture's volume is sampled at level 0 alone where it is provably magnified
    // over its draw (solidVolumeMagnified: the same picture, cheaper on llvmpipe). False
    // (measurement only, texel-bench-solid's "mip chain always" row): its whole chain always.
    bool solidLevelZeroWhenMagnified = true;
    // An anisotropic image on a planar mesh is sampled trilinearly in a view whose footprints
    // are provably at most kIsotropicRatio anisotropic (passes/material/footprint_anisotropy.h:
    // as close to the exact footprint or closer, and cheaper on llvmpipe). False (measurement
    // and tests only, BM_PeerQuadAblation's "anisotropic sampler always"): the anisotropic one.
    bool isotropicWhenRound = true;

    // The colour format of the view's target and of every surface pipeline.
    VkFormat colorFormat() const { return display == VK_FORMAT_UNDEFINED ? kHdrFormat : display; }
    auto operator<=>(const FrameVariant&) const = default;
};

// lighting.glsl's TEXEL_SHADOWS, TEXEL_LIGHTS and TEXEL_POINT_LIGHTS, frame.glsl's TEXEL_DISPLAY; ids below 64
// are the techniques' own. lighting.glsl's TEXEL_SHININESS is per draw, not per frame: a
// material's (MaterialKey::shininess, passes/material/surface_material.h).
constexpr uint32_t kShadowsConstantId = 64;
constexpr uint32_t kLightsConstantId = 65;
constexpr uint32_t kDisplayConstantId = 66;
constexpr uint32_t kPointLightsConstantId = 67;
constexpr uint32_t kShininessConstantId = 68;
constexpr uint32_t kGreyLightsConstantId = 69;
inline void specializeLighting(SpecializationConstants& constants, const FrameVariant& variant) {
    constants.set(kShadowsConstantId, variant.shadows);
    constants.set(kLightsConstantId, variant.lights);
    constants.set(kDisplayConstantId, variant.display != VK_FORMAT_UNDEFINED);
    constants.set(kPointLightsConstantId, variant.pointLights);
    constants.set(kGreyLightsConstantId, variant.greyLights);
}

// The scene's environment as one frame's graph sees it (passes/envmap/environment_map.h,
// docs/environment.md): the cube with its mips, its lat-long and sphere maps, and the uniforms
// (rotation, intensity, mip count) that shaders/common/environment.glsl reads. Handles are
// invalid when the scene has no environment.
struct EnvironmentResources {
    ImageHandle cube, latLong, sphereMap; // sampled in their whole (every mip)
    ImageHandle prefiltered;              // GGX-prefiltered cube, a roughness per level
    BufferHandle uniforms;                // EnvironmentUniforms, std140
    VkSampler cubeSampler = VK_NULL_HANDLE, mapSampler = VK_NULL_HANDLE;
    uint32_t mipLevels = 0;         // the cube's
    uint32_t faceSize = 0;          // the cube's level 0 side, texels
    glm::vec2 rotation{1.0f, 0.0f}; // cos, sin of the rotation about +y (EnvironmentUniforms)
    bool background = false;        // drawn behind everything (FrameStage::Background)
    bool present() const { return cube.valid(); }
};

struct FrameResources {
    VkExtent2D extent{};
    FrameVariant variant;
    // FrameUniforms of this view: camera, lights, shadow matrices (frame_data.h).
    BufferHandle uniforms;
    ImageHandle hdr;   // linear HDR radiance, kHdrFormat (whole, or layer hdrLayer of it)
    ImageHandle depth; // kDepthFormat, 2D
    uint32_t hdrLayer = PassBuilder::allLayers;
    // The view's camera and what follows from it: mirrored views render with clockwise front
    // faces, so gl_FrontFacing (by which shaders flip normals) means the same in every view.
    ViewCamera camera;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    // The part of the target that is seen (ViewDesc::scissor): every pass drawing through
    // colorAttachment/depthAttachment draws only there. Unset: all of it.
    std::optional<VkRect2D> scissor;
    std::string viewName; // empty for the main view
    // Indexed by draw: true for the draws this view leaves out (ViewDesc::hidden).
    std::vector<bool> hidden;
    // Records another view of the scene into the same graph (sharing the shadow maps); empty
    // inside views recorded this way (one level: a mirror seen in a mirror is not reflected).
    ViewRecorder recordView;
    // Depth 2D array, one layer per shadowed light (FrameUniforms::shadow), read with a
    // comparison sampler; a cleared 1-layer map when no light casts shadows.
    ImageHandle shadowMaps;
    VkSampler shadowSampler = VK_NULL_HANDLE;
    SceneResources scene;             // the GpuScene's buffers and images, imported once
    EnvironmentResources environment; // imported once per frame, shared by its views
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

    // In a graphics pass's setup: the view's colour (its layer) and depth as attachments, with
    // the view's front face. Store the returned versions back into hdr / depth.
    [[nodiscard]] ImageHandle colorAttachment(PassBuilder& b) {
        drawState(b);
        return b.colorAttachment(hdr, colorLoad(), 0, hdrLayer);
    }
    // The colour attachment of a pass that writes every pixel of the view (the environment
    // background): when it is the first to draw and the whole target is seen, it neither clears
    // nor loads (nothing of the clear colour would survive it). Else colorAttachment's.
    [[nodiscard]] ImageHandle coveringColorAttachment(PassBuilder& b) {
        if (colorCleared_ || scissor) return colorAttachment(b);
        colorCleared_ = true;
        drawState(b);
        return b.colorAttachment(hdr, AttachmentLoad::dontCare(), 0, hdrLayer);
    }
    [[nodiscard]] ImageHandle depthAttachment(PassBuilder& b) {
        drawState(b);
        return b.depthAttachment(depth, depthLoad());
    }
    // A pass name in this view: "forward" in the main view, "mirror: forward" in another.
    std::string passName(const std::string& name) const {
        return viewName.empty() ? name : viewName + ": " + name;
    }
    // The subset of `draws` this view shows.
    std::vector<uint32_t> shown(std::span<const uint32_t> draws) const {
        std::vector<uint32_t> out;
        for (uint32_t i : draws)
            if (i >= hidden.size() || !hidden[i]) out.push_back(i);
        return out;
    }

  private:
    void drawState(PassBuilder& b) const {
        b.frontFace(frontFace);
        if (scissor) b.scissor(*scissor);
    }
    bool colorCleared_ = false, depthCleared_ = false;
};

} // namespace texel
