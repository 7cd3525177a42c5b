#pragma once
// Decals (the scene's [[decal]] list, docs/scene.md): surface detail drawn over the opaque
// techniques' frame, before the blended ones. Two forms of the lecture's first method of
// simulating surface detail ("表面细节多边形"):
//   - detail polygons: built on the CPU once (decal_geometry.h) from the pattern's alpha and
//     cut out of the target mesh's triangles, drawn by the target's model matrix with
//     slope-scaled depth bias towards the camera, depth-tested (LESS_OR_EQUAL) against the
//     surface and not writing depth, alpha-blended and lit like the surface;
//   - projected decals: a box drawn after them that reads the frame's depth as a sampled image
//     (the graph orders the passes and makes the barrier from their declared accesses),
//     reconstructs each pixel's world point, and tints the pixels whose point is inside.
// Every pipeline (one per pattern and form) is made by the constructor, before the first frame.
#include "engine/core/image_data.h"
#include "engine/memory/allocator.h"
#include "engine/render/frame_data.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "engine/resources/sampler_cache.h"
#include "passes/frame/frame_resources.h"

#include <map>
#include <memory>
#include <vector>

namespace texel {

// The work budget of all decals' detail polygons together (README, "Input limits"): one vertex
// buffer of at most this many bytes (48 bytes a vertex), also within the device's largest
// allocation. Beyond it the scene is an input error naming the decal that passed it.
inline constexpr size_t kMaxDetailPolygonBytes = size_t(1) << 30;

// The detail polygons' depth bias, in the units of DepthBias (Vulkan "Depth Bias"): towards
// the camera by 4 steps of the depth format plus 1/16 of the polygon's depth change per pixel.
// The polygons are the surface's own triangles cut up and drawn with its model matrix, so their
// depth differs from the surface's by rounding only: 4 steps alone left no hole on lavapipe
// (the sweep in tests/conformance/decal_test.cpp; none: 895 holes). The slope term covers
// vertices snapped to a different sub-pixel than the surface's (Vulkan guarantees 4 bits of
// sub-pixel precision: 1/16 pixel) on other devices; it is what lifts the decal at grazing
// angles (0.013 view units at 84 degrees from the normal, 3.2 units away).
inline constexpr DepthBias kDetailPolygonBias{true, -4.0f, -1.0f / 16.0f, 0.0f};

struct DecalOptions {
    // Tests only: the detail polygons write their (biased) depth, so a test can read back how
    // far in front of the surface they are. Otherwise the picture is the same.
    bool writeDepth = false;
    // Tests only: the bias, to show what happens without it.
    DepthBias polygonBias = kDetailPolygonBias;
};

class DecalRenderer {
  public:
    // InputError naming "decal.N" when a decal cannot be placed on its mesh.
    DecalRenderer(Context& ctx, Allocator& allocator, SamplerCache& samplers, const GpuScene& scene,
                  const FrameVariant& variant, const DecalOptions& options = {});

    // Adds the decal passes: reads and writes frame.hdr (and reads frame.depth), storing the
    // new versions back. Nothing when the scene has no decals.
    void record(RenderGraph& graph, FrameResources& frame) const;

    // The work shared by decals, done once (tests): target meshes built (an OBJ read) and
    // outlines traced, one per distinct file or shape and per distinct outline.
    size_t meshesBuilt() const { return meshesBuilt_; }
    size_t outlinesMade() const { return outlinesMade_; }

  private:
    struct PolygonDraw {
        const Pipeline* pipeline;
        DrawConstants constants; // the target's, colour = the decal's (a = opacity)
        uint32_t firstVertex, vertexCount;
        const Image* pattern; // an image pattern, or null for a built-in
    };
    struct ProjectedDraw {
        const Pipeline* pipeline;
        DrawConstants constants; // model = box -> world
        const Image* pattern;
    };
    // An image pattern: as loaded (RGBA8, which the outline is traced from; released once the
    // detail polygons are built) and on the GPU (R8G8B8A8_SRGB with a full mip chain).
    struct PatternImage {
        ImageData pattern;
        std::unique_ptr<Image> gpu;
    };
    // Loads and uploads every decal's pattern image, once per file; InputError naming
    // "decal.N.pattern" when one does not load.
    void loadPatternImages(Context& ctx, Allocator& allocator, const Scene& scene);
    std::map<const Image*, ImageHandle> importPatterns(RenderGraph& graph) const;
    void recordPolygons(RenderGraph& graph, FrameResources& frame,
                        const std::map<const Image*, ImageHandle>& patterns) const;
    void recordProjected(RenderGraph& graph, FrameResources& frame,
                         const std::map<const Image*, ImageHandle>& patterns) const;

    std::vector<std::unique_ptr<Pipeline>> pipelines_;
    std::vector<PolygonDraw> polygons_;
    std::vector<ProjectedDraw> projected_;
    Buffer vertices_; // every detail polygon, host-visible, written once
    bool writeDepth_ = false;
    VkSampler depthSampler_ = VK_NULL_HANDLE;
    VkSampler patternSampler_ = VK_NULL_HANDLE;
    std::map<std::string, PatternImage> patternImages_; // by path
    size_t meshesBuilt_ = 0, outlinesMade_ = 0;
};

} // namespace texel
