#pragma once
// texel-view's debug view (key G, the panel's "view"): the frame's HDR target or its depth
// buffer drawn over the display image in place of the tonemapped picture, as one graph pass
// that samples the image (the graph makes it readable). One pipeline per view (a
// specialization constant), made at construction.
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/scene.h"

#include <array>
#include <string>
#include <vector>

namespace texel {

enum class DebugView { Final, Hdr, Depth };
// "final", "hdr", "depth": the panel's and the log's names.
const std::vector<std::string>& debugViewNames();

class DebugViewPass {
  public:
    DebugViewPass(Context& ctx, SamplerCache& samplers, VkFormat displayFormat);

    // Writes `view` of the frame (its `hdr` or `depth` image) into `display`; returns its new
    // version (`display` itself for DebugView::Final, and for Hdr when `hdr` is not valid: a
    // frame drawn directly into the display has none). `camera` gives depth's near and far.
    ImageHandle record(RenderGraph& graph, DebugView view, ImageHandle display, ImageHandle hdr,
                       ImageHandle depth, const Camera& camera) const;

  private:
    std::array<Pipeline, 2> pipelines_; // Hdr, Depth
    VkSampler sampler_;
};

} // namespace texel
