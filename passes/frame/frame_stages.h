#pragma once
// The sequence every view of a frame is recorded in (FrameRenderer::recordView). A feature adds
// its passes at a stage (FrameRenderer::addStage) instead of editing the frame: a background
// (a sky) before the surfaces, the opaque techniques, the decals over them, the blended
// techniques last. Within a stage, entries run in the order they were added. Shadow maps come
// before every view (once per frame, shared) and tonemapping after the main one.
#include "engine/graph/render_graph.h"
#include "passes/frame/frame_resources.h"

#include <functional>
#include <string>

namespace texel {

enum class FrameStage { Background, Opaque, Decals, Blended };

// Adds the stage's passes for one view: draws into view.hdr / view.depth (taking
// view.colorAttachment()/depthAttachment()) and stores the versions it wrote back.
using StageRecorder = std::function<void(RenderGraph& graph, FrameResources& view)>;

struct StageEntry {
    FrameStage stage;
    std::string name;
    StageRecorder record;
};

} // namespace texel
