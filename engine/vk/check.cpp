#include "engine/vk/check.h"

#include "engine/core/out_of_memory.h"

#include <string>

namespace texel {

const char* vkResultName(VkResult result) {
    switch (result) {
#define TEXEL_CASE(r)                                                                              \
    case r:                                                                                        \
        return #r;
        TEXEL_CASE(VK_SUCCESS)
        TEXEL_CASE(VK_NOT_READY)
        TEXEL_CASE(VK_TIMEOUT)
        TEXEL_CASE(VK_INCOMPLETE)
        TEXEL_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        TEXEL_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        TEXEL_CASE(VK_ERROR_INITIALIZATION_FAILED)
        TEXEL_CASE(VK_ERROR_DEVICE_LOST)
        TEXEL_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        TEXEL_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        TEXEL_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        TEXEL_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        TEXEL_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        TEXEL_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        TEXEL_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        TEXEL_CASE(VK_ERROR_FRAGMENTED_POOL)
        TEXEL_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        TEXEL_CASE(VK_ERROR_SURFACE_LOST_KHR)
        TEXEL_CASE(VK_SUBOPTIMAL_KHR)
        TEXEL_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef TEXEL_CASE
    default:
        return "VK_ERROR_(unknown)";
    }
}

void vkCheck(VkResult result, const char* call) {
    if (result >= 0) return;
    std::string name(call);
    if (auto paren = name.find('('); paren != std::string::npos) name.resize(paren);
    // Out of memory is reported with the stage it happened in (engine/core/out_of_memory.h).
    if (result == VK_ERROR_OUT_OF_HOST_MEMORY || result == VK_ERROR_OUT_OF_DEVICE_MEMORY)
        throw OutOfMemoryError(name + " failed: " + vkResultName(result));
    throw Error(name + " failed: " + vkResultName(result));
}

} // namespace texel
