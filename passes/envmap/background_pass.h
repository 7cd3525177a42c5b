#pragma once
// The environment drawn behind everything (FrameStage::Background, its own graph pass): the
// cube's six faces as squares around the eye at infinity (depth 1), each pixel its face's
// texel at the view ray's face coordinate, read from the cube as a 2D array of faces
// (shaders/envmap/background.vert.glsl says why that is exact and cheaper than a cube lookup).
// Where the scene has an environment with background = true it replaces the clear colour: as
// the first pass of a view seen whole it writes every pixel, so it does not clear the colour
// first (FrameResources::coveringColorAttachment). It writes the frame's output format
// (frame.glsl's frameOutput): HDR radiance, or with direct display the tonemapped value itself,
// so a background does not take the frame off direct display
// (tests/conformance/direct_display_test.cpp).
#include "engine/render/pipeline.h"
#include "passes/envmap/background_measurement.h"
#include "passes/frame/frame_resources.h"
#include "passes/frame/pipeline_variants.h"

namespace texel {

class BackgroundPass {
  public:
    // `measurement`: FrameRendererOptions::background (measurement only; the default is texel's).
    BackgroundPass(Context& ctx, BackgroundMeasurement measurement);
    // The pipeline of the variant's colour format (HDR or display), before the frames that use
    // it.
    void prepare(const FrameVariant& variant);
    // Draws into view.hdr in its variant's format; nothing when the view has no environment.
    void record(RenderGraph& graph, FrameResources& view) const;

  private:
    Pipeline createPipeline(const FrameVariant& variant, bool ray) const;
    Context& ctx_;
    BackgroundMeasurement measurement_;
    // By FrameVariant::colorFormat(): the faces' geometry (and the rays' when measured).
    PipelineVariants<VkFormat> facePipelines_, rayPipelines_;
};

} // namespace texel
