#pragma once
// Samplers are few and immutable: the cache creates each distinct one once and owns it.
// Every SamplerDesc field is part of the key.
#include "engine/vk/context.h"

#include <map>
#include <tuple>

namespace texel {

struct SamplerDesc {
    VkFilter magFilter = VK_FILTER_LINEAR;
    VkFilter minFilter = VK_FILTER_LINEAR;
    VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    VkSamplerAddressMode addressMode = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    // The v (and w) axis's mode when it differs from u's (a glTF sampler's wrapT); MAX_ENUM:
    // addressMode on every axis.
    VkSamplerAddressMode addressModeV = VK_SAMPLER_ADDRESS_MODE_MAX_ENUM;
    float maxAnisotropy = 1.0f; // > 1 enables anisotropic filtering when the device has it
    float maxLod = VK_LOD_CLAMP_NONE;
    // Depth comparison (sampler2DShadow): texture() returns compareOp(reference, depth) as 0/1,
    // and with LINEAR filters a filtered mix of the 2x2 comparisons (hardware PCF).
    bool compareEnable = false;
    VkCompareOp compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    // What CLAMP_TO_BORDER reads outside the image; a shadow map wants OPAQUE_WHITE (depth 1:
    // nothing beyond the map occludes).
    VkBorderColor borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;

    auto key() const {
        return std::tie(magFilter, minFilter, mipmapMode, addressMode, addressModeV, maxAnisotropy,
                        maxLod, compareEnable, compareOp, borderColor);
    }
    bool operator<(const SamplerDesc& o) const { return key() < o.key(); }
};

class SamplerCache {
  public:
    explicit SamplerCache(Context& context) : context_(context) {}
    ~SamplerCache();
    SamplerCache(const SamplerCache&) = delete;
    SamplerCache& operator=(const SamplerCache&) = delete;

    VkSampler get(const SamplerDesc& desc);

  private:
    Context& context_;
    std::map<SamplerDesc, VkSampler> samplers_;
};

} // namespace texel
