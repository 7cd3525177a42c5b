#include "engine/resources/sampler_cache.h"

#include "engine/vk/check.h"

#include <algorithm>

namespace texel {

SamplerCache::~SamplerCache() {
    for (auto& [desc, sampler] : samplers_)
        vkDestroySampler(context_.device(), sampler, nullptr);
}

VkSampler SamplerCache::get(const SamplerDesc& desc) {
    if (auto it = samplers_.find(desc); it != samplers_.end()) return it->second;
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = desc.magFilter;
    info.minFilter = desc.minFilter;
    info.mipmapMode = desc.mipmapMode;
    info.addressModeU = info.addressModeV = info.addressModeW = desc.addressMode;
    if (desc.addressModeV != VK_SAMPLER_ADDRESS_MODE_MAX_ENUM)
        info.addressModeV = info.addressModeW = desc.addressModeV;
    const bool aniso = desc.maxAnisotropy > 1.0f && context_.features().samplerAnisotropy;
    info.anisotropyEnable = aniso;
    info.maxAnisotropy =
        aniso ? std::min(desc.maxAnisotropy, context_.features().maxAnisotropy) : 1.0f;
    info.minLod = 0.0f;
    info.maxLod = desc.maxLod;
    info.compareEnable = desc.compareEnable;
    info.compareOp = desc.compareOp;
    info.borderColor = desc.borderColor;
    VkSampler sampler;
    TEXEL_VK(vkCreateSampler(context_.device(), &info, nullptr, &sampler));
    samplers_.emplace(desc, sampler);
    return sampler;
}

} // namespace texel
