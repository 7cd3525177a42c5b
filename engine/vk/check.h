#pragma once
// Every VkResult is checked; a failure throws texel::Error naming the call.
#include "engine/core/error.h"
#include <vulkan/vulkan.h>

namespace texel {

const char* vkResultName(VkResult result);

// Throws Error("<call> failed: VK_ERROR_..."). Out-of-date/suboptimal are not errors here.
void vkCheck(VkResult result, const char* call);

} // namespace texel

// TEXEL_VK(vkCreateFoo(...)) checks the result and names the call in the error.
#define TEXEL_VK(call) ::texel::vkCheck((call), #call)
