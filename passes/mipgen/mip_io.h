#pragma once
// Helpers around MipGenerator for tests, benchmarks and tools: put level 0 of an image on the
// GPU without touching the other levels, and the vkCmdBlitImage chain that MipGenerator is
// compared with (a baseline, not a reference: its filter is implementation-defined).
#include "engine/core/image_data.h"
#include "engine/graph/render_graph.h"
#include "engine/resources/buffer.h"

#include <deque>

namespace texel {

// Adds a transfer pass copying `level0` (layers stacked vertically: height = image height x
// layers) into mip 0 of every layer of `target`; the staging buffer goes into `staging`, which
// must outlive the graph's run. Returns the handle after the copy.
ImageHandle uploadLevel0(RenderGraph& graph, Allocator& allocator, std::deque<Buffer>& staging,
                         ImageHandle target, const ImageDesc& desc, const ImageData& level0);

// One vkCmdBlitImage (LINEAR) transfer pass per level, all layers. desc.mipLevels resolved.
ImageHandle recordBlitChain(RenderGraph& graph, ImageHandle image, const ImageDesc& desc);

} // namespace texel
