#pragma once
// One frame's render graph for a swapchain image: the renderer's frame drawn into it (directly,
// or tonemapped into it), the debug view's image in place of the picture when one is picked,
// the panel over it, a readback when a screenshot is due; exported for presentation and
// recorded into the presenter's command buffer, with no pipeline created while recording.
#include "engine/graph/render_graph.h"
#include "engine/render/upload.h"
#include "tools/texel-view/viewer_session.h"

#include <cstdint>
#include <memory>

namespace texel {

// Records into `graph` (the caller keeps it until the frame is done) the frame for swapchain
// image `image`, which its acquire made available at colour output. Returns the screenshot's
// readback when `screenshot` (its result is there once the frame's fence has signalled), else
// null. A debug view the scene no longer has (a scene replaced since it was picked) goes back to
// the final picture.
std::unique_ptr<Readback> recordFrame(ViewerSession& s, RenderGraph& graph, uint32_t image,
                                      bool screenshot);

} // namespace texel
