#pragma once
// Renders one frame of a scene offscreen: upload (once), technique, tonemap, readback.
// Used by texel-render and by the conformance tests, so both see the same path.
#include "engine/core/image_data.h"
#include "engine/graph/render_graph.h"
#include "engine/graph/transient_cache.h"
#include "engine/render/gpu_scene.h"
#include "passes/technique.h"
#include "passes/tonemap/tonemap_pass.h"

#include <memory>
#include <string>
#include <vector>

namespace texel {

struct RenderRequest {
    bool readHdr = false;       // also read back the linear HDR image (for EXR output)
    bool timings = false;       // GPU timestamps per pass
    bool submitPerPass = false; // exact per-pass graphics times on lavapipe (see LAVAPIPE.md)
};

struct RenderResult {
    ImageData display; // 8-bit sRGB RGBA
    ImageData hdr;     // RGBA16F linear, when requested
    std::vector<PassTiming> timings;
    std::string graphDump;
};

class FrameRenderer {
  public:
    FrameRenderer(Context& ctx, Allocator& allocator, const Scene& scene);
    RenderResult render(const RenderRequest& request = {});
    const GpuScene& gpuScene() const { return *gpuScene_; }

  private:
    Context& ctx_;
    Allocator& allocator_;
    SamplerCache samplers_;
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<Technique> technique_;
    TonemapPass tonemap_;
    Buffer frameBuffer_;
    // Frames reuse their transient images instead of re-creating them.
    std::shared_ptr<TransientCache> transients_ = std::make_shared<TransientCache>();
};

} // namespace texel
