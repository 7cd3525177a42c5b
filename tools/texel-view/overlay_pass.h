#pragma once
// Draws Dear ImGui's frame (ImDrawData) over the display image as one graph pass after
// tonemapping: the attachment is loaded and blended over; the graph draws it inside the
// rendering of the pass before (which wrote the display with the same attachments), so it costs
// no barrier and no render pass of its own. The font atlas is uploaded once, at construction; each frame's
// vertices and indices go to host-visible buffers the pass owns (texel-view has one frame in
// flight: record() is called after the previous frame's fence, so the buffers are free).
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "engine/resources/sampler_cache.h"

#include <array>
#include <vector>

struct ImDrawData;
struct ImDrawList;
struct ImDrawCmd;
struct ImVec2;

namespace texel {

class OverlayPass {
  public:
    // Needs ImGui's context with its fonts added (the atlas is built here).
    OverlayPass(Context& ctx, Allocator& allocator, SamplerCache& samplers, VkFormat format);

    // Blends `drawData` over `display` (ImGui's display size must be the image's); returns the
    // new version. Nothing is added when there is nothing to draw. `depth` (kDepthFormat, or
    // invalid): the depth attachment the pass that last wrote `display` rendered with; the
    // overlay then declares it too (neither tested nor written), so the graph draws it inside
    // that pass's rendering (no barrier, no pass of its own: render_graph.h, execute).
    ImageHandle record(RenderGraph& graph, ImageHandle display, const ImDrawData& drawData,
                       ImageHandle depth = {});

  private:
    // Grows `buffer` to at least `bytes` (powers of two, so a growing panel reallocates rarely).
    void reserve(Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage, const char* name);

    Allocator& allocator_;
    // One draw's triangles: solid ones skip the atlas fetch (imgui.frag's SAMPLE_ATLAS).
    struct Run {
        uint32_t firstIndex, indexCount; // within the command
        bool solid;
    };
    struct Draw {
        VkRect2D scissor;
        uint32_t indexCount, firstIndex;
        int32_t vertexOffset;
        bool solid;
    };
    static std::vector<Run> solidRuns(const ImDrawList& list, const ImDrawCmd& cmd, ImVec2 white);

    // [solid + 2 * with depth]: textured or solid; colour only or with a kDepthFormat attachment.
    std::array<Pipeline, 4> pipelines_;
    VkSampler sampler_;
    Image atlas_;
    Buffer vertices_, indices_;
};

} // namespace texel
