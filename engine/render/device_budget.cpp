#include "engine/render/device_budget.h"

#include "engine/core/error.h"

#include <algorithm>

namespace texel {
namespace {

std::string mib(VkDeviceSize bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

} // namespace

DeviceLimits deviceLimits(const Context& ctx) {
    VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &m3};
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &p);
    DeviceLimits l;
    l.maxAllocation = m3.maxMemoryAllocationSize;
    l.maxImage2D = p.properties.limits.maxImageDimension2D;
    l.maxLayers = p.properties.limits.maxImageArrayLayers;
    return l;
}

void checkAllocation(const DeviceLimits& limits, VkDeviceSize bytes, const std::string& key,
                     const std::string& what) {
    if (limits.maxAllocation == 0 || bytes <= limits.maxAllocation) return;
    throw InputError(key + ": " + what + " would be one allocation of " + mib(bytes) +
                     ", over the device's limit of " + mib(limits.maxAllocation) +
                     " (maxMemoryAllocationSize)");
}

void checkSceneFitsDevice(const Scene& scene, const DeviceLimits& limits) {
    // The HDR colour target is RGBA16F (8 bytes a texel), the largest of the frame's images.
    const uint32_t w = scene.output.width, h = scene.output.height;
    checkAllocation(limits, VkDeviceSize(w) * h * 8, "'output.width' x 'output.height'",
                    "the " + std::to_string(w) + "x" + std::to_string(h) +
                        " HDR colour target (RGBA16F)");
    // Shadow maps: one D32 depth array, every layer at the largest shadow_map_size.
    uint32_t layers = 0, size = 0;
    size_t largest = 0;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (!l.shadow) continue;
        layers += l.type == Light::Type::Point ? 6 : 1;
        if (l.shadowMapSize > size) size = l.shadowMapSize, largest = i;
    }
    if (layers == 0) return;
    const std::string key = "'light." + std::to_string(largest) + ".shadow_map_size'";
    if (limits.maxImage2D && size > limits.maxImage2D)
        throw InputError(key + ": " + std::to_string(size) + " is over the device's " +
                         std::to_string(limits.maxImage2D) + " texels per side");
    if (limits.maxLayers && layers > limits.maxLayers)
        throw InputError(key + ": the shadow maps need " + std::to_string(layers) +
                         " layers, over the device's " + std::to_string(limits.maxLayers));
    checkAllocation(limits, VkDeviceSize(size) * size * 4 * layers, key,
                    "the shadow maps (" + std::to_string(layers) + " layers of " +
                        std::to_string(size) + "x" + std::to_string(size) + " D32)");
}

} // namespace texel
