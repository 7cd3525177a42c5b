#pragma once
// When the graph records a graphics pass inside the dynamic rendering the pass before it began,
// instead of ending that rendering, recording barriers and beginning its own (execute.cpp;
// dump() marks such passes).
#include "engine/graph/compiled.h"

namespace texel {

// Whether graphics pass `next`, recorded right after `pass`, draws inside `pass`'s rendering:
// it renders to exactly the same attachments (images, subresources and accesses: so the same
// views, formats and extent), loads them all, and its only barriers are on those attachments
// without a layout change (attachment after attachment, which draws of one render pass instance
// need no barrier for: rasterization order orders them). On lavapipe every barrier waits for the
// device to go idle, so a separate pass after the frame's last one (texel-view's panel, blended
// over the picture) would serialize its set-up behind all the frame's rasterization.
bool drawsInRenderingOf(const CompiledPass& pass, const CompiledPass& next);

} // namespace texel
