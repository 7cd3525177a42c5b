#pragma once
// The summed-area table of a scene texture, as GpuScene's upload precomputes it for materials
// with filter = sat: level 0 decoded to linear RGBA32F by a same-size NEAREST blit
// (vkCmdBlitImage converts sRGB to linear on read: the SAT must sum linear values, not sRGB
// bytes), then passes/sat into the texture's table and mean buffers, left readable by fragment
// shaders.
#include "engine/graph/render_graph.h"
#include "engine/resources/image.h"
#include "passes/sat/sat_generator.h"

namespace texel {

class TextureSat {
  public:
    explicit TextureSat(Context& ctx) : ctx_(ctx), generator_(ctx) {}
    // Adds the passes; InputError when the device cannot blit the texture into RGBA32F.
    void record(RenderGraph& graph, ImageHandle texture, const Image& image, BufferHandle table,
                BufferHandle mean);

  private:
    Context& ctx_;
    SatGenerator generator_;
};

} // namespace texel
