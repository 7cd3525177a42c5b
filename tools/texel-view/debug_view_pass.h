#pragma once
// texel-view's debug view (key G, the panel's "view", the script's "view"): a graph image of the
// frame drawn over the display image in place of the tonemapped picture, as one graph pass that
// samples the image (the graph makes it readable):
//   hdr, depth      the main view's HDR target and depth buffer, window-sized, pixel for pixel
//   shadow LAYER    a layer of the shadow-map array (its depth, as stored)
//   image DRAW NAME LEVEL  a draw's image at a mip level: its texture ("texture") or a
//                   technique's image parameter (a height or normal map, a derived image)
//   sat DRAW        a draw's summed-area table, normalized by the image's sum
// The last three are scaled to fit the window (an integer factor when smaller) from the top
// left and show stored values: a pixel's byte is round(255 v) (shaders/overlay/
// debug_image.frag.glsl). One pipeline per kind (specialization constants, variants), made at
// construction.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/scene.h"

#include <array>
#include <string>
#include <vector>

namespace texel {

enum class DebugView { Final, Hdr, Depth, Shadow, Image, Sat };
// "final", "hdr", "depth", "shadow", "image", "sat": the panel's, the script's and the log's
// names, in DebugView's order.
const std::vector<std::string>& debugViewNames();

// What the debug view shows.
struct DebugSource {
    DebugView view = DebugView::Final;
    uint32_t layer = 0;            // Shadow
    uint32_t draw = 0;             // Image, Sat: GpuScene::draws()'s index
    std::string image = "texture"; // Image: "texture" or a GpuDraw::images name
    uint32_t level = 0;            // Image: mip level
    bool operator==(const DebugSource&) const = default;
};
// "final", "shadow 0", "image 0 texture 2", "sat 0": the script's syntax, printed on a change.
std::string describe(const DebugSource& source);

// One image the debug view can show, for the panel's list.
struct DebugImageEntry {
    uint32_t draw;
    std::string image; // "texture" or a parameter's name
    uint32_t width, height, levels;
};
// The images of `scene`'s draws (textures that are not 1x1 placeholders, technique images) and
// the draws with a SAT.
struct DebugCatalog {
    uint32_t shadowLayers = 0;
    std::vector<DebugImageEntry> images;
    std::vector<uint32_t> satDraws;
};
DebugCatalog debugCatalog(const GpuScene& scene, uint32_t shadowLayers);

// The frame's images a debug view may read (FrameRenderer::addFrame's outputs).
struct DebugInputs {
    ImageHandle hdr, depth, shadowMaps;
    const SceneResources* scene = nullptr;
};

class DebugViewPass {
  public:
    DebugViewPass(Context& ctx, SamplerCache& samplers, VkFormat displayFormat);

    // Writes `source` into `display`; returns its new version (`display` itself for Final, for
    // Hdr when there is no HDR image — a frame drawn directly into the display has none — and
    // for a source the frame does not have: InputError is the caller's check, checkSource).
    // `camera` gives depth's near and far.
    ImageHandle record(RenderGraph& graph, const DebugSource& source, ImageHandle display,
                       const DebugInputs& inputs, const GpuScene& scene,
                       const Camera& camera) const;

    // InputError naming what `source` asks that `scene` (with `shadowLayers` layers) lacks.
    static void checkSource(const DebugSource& source, const GpuScene& scene,
                            uint32_t shadowLayers);

  private:
    ImageHandle recordWindowSized(RenderGraph& graph, DebugView view, ImageHandle display,
                                  const DebugInputs& inputs, const Camera& camera) const;
    std::array<Pipeline, 2> pipelines_; // Hdr, Depth
    Pipeline image_, array_, sat_;      // debug_image.frag's variants
    VkSampler sampler_;
};

} // namespace texel
