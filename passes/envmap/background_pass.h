#pragma once
// The environment drawn behind everything (FrameStage::Background, its own graph pass): a
// full-screen triangle at the far plane, depth-tested against the view's cleared depth, each
// pixel the cube's radiance along its view ray. Where the scene has an environment with
// background = true it replaces the clear colour.
#include "engine/render/pipeline.h"
#include "passes/frame/frame_resources.h"

namespace texel {

class BackgroundPass {
  public:
    explicit BackgroundPass(Context& ctx);
    // Draws into view.hdr (depth-tested against view.depth, not written); nothing when the view
    // has no environment.
    void record(RenderGraph& graph, FrameResources& view) const;

  private:
    Pipeline pipeline_;
};

} // namespace texel
