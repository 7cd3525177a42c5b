#pragma once
// A view: the scene's stages (background, opaque techniques, decals, blended techniques)
// recorded for one camera into one target, inside the frame's graph. The main camera is one
// view; a technique or stage may ask for more (a planar mirror's reflected camera, the six
// faces of a dynamic cube map) through FrameResources::recordView, and sample what they drew in
// a later pass. Every view of a frame shares its shadow maps and the scene's resources; each has
// its own uniform buffer (camera + lights), written by the graph, so views never share a host
// buffer and frames may overlap.
#include "engine/graph/render_graph.h"
#include "engine/render/view_camera.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace texel {

struct ViewDesc {
    std::string name; // names its passes in labels and timings ("NAME: forward")
    ViewCamera camera;
    VkExtent2D extent{};
    // The colour target (kHdrFormat): a new transient when not valid, else this image, or one
    // layer (array layer, cube face) of it. Depth is always a transient of the view's own.
    ImageHandle color;
    uint32_t layer = PassBuilder::allLayers;
    // Draws (indices into GpuScene::draws()) the view leaves out: a mirror leaves out itself.
    std::vector<uint32_t> hidden;
    // The part of the target that is seen, when something opaque covers the rest (texel-view's
    // panel): the view's passes draw only there (PassBuilder::scissor). The camera and its
    // projection are the whole target's, so what is drawn equals the unclipped view's pixels.
    std::optional<VkRect2D> scissor;
};

struct ViewOutput {
    ImageHandle color; // linear HDR radiance, the version the view's last pass wrote
    ImageHandle depth;
};

// Records a view into the graph it is given (FrameRenderer's, see FrameResources::recordView).
using ViewRecorder = std::function<ViewOutput(RenderGraph&, const ViewDesc&)>;

} // namespace texel
