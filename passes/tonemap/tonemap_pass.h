#pragma once
// Resolve pass: linear HDR radiance -> an 8-bit sRGB display image (exposure, then clamp,
// Reinhard or ACES). The output is a color attachment of an _SRGB format, so the sRGB
// encoding is done by the hardware on store.
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"

#include <optional>
#include <string>

namespace texel {

constexpr VkFormat kDisplayFormat = VK_FORMAT_R8G8B8A8_SRGB;

enum class ToneMap { Clamp = 0, Reinhard = 1, Aces = 2 };
// "clamp", "reinhard", "aces"; InputError otherwise.
ToneMap toneMapFromName(const std::string& name);

class TonemapPass {
  public:
    TonemapPass(Context& ctx, SamplerCache& samplers, VkFormat outputFormat = kDisplayFormat);

    // Reads `hdr`, returns a new display image of the same size (or writes into `target` if valid).
    // With `scissor`, only that part of the target is written (the rest stays undefined).
    ImageHandle record(RenderGraph& graph, ImageHandle hdr, float exposure, ToneMap mode,
                       ImageHandle target = {},
                       std::optional<VkRect2D> scissor = std::nullopt) const;

  private:
    Pipeline pipeline_;
    VkSampler sampler_;
    VkFormat format_;
};

} // namespace texel
