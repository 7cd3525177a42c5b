#pragma once
// What one allocation may hold on the device, checked where the scene is planned so that a
// scene asking for more is an input error naming its key (exit 2) before the device works,
// rather than "out of memory" in vkBindImageMemory, or a crash in the driver (llvmpipe's
// compiled shaders fault on a vertex buffer past its 2 GiB allocation limit).
#include "engine/scene/scene.h"
#include "engine/vk/context.h"

#include <string>

namespace texel {

struct DeviceLimits {
    VkDeviceSize maxAllocation = 0; // maxMemoryAllocationSize (Vulkan 1.1)
    uint32_t maxImage2D = 0;        // maxImageDimension2D
    uint32_t maxLayers = 0;         // maxImageArrayLayers
};
DeviceLimits deviceLimits(const Context& ctx);

// InputError "KEY: WHAT would be one allocation of N MiB, over the device's limit of M MiB
// (maxMemoryAllocationSize)" when `bytes` exceeds it.
void checkAllocation(const DeviceLimits& limits, VkDeviceSize bytes, const std::string& key,
                     const std::string& what);

// The allocations the scene alone decides, each against the limits: the frame's colour and
// depth targets (output.width x output.height) and the shadow maps (one depth array of every
// shadowed light's layers -- 1 per directional, 6 per point light -- at the largest
// shadow_map_size), and every image file the scene uploads, its size read from its header
// (textures, image parameters with their mip chains, decal patterns, and the relief quadtree's
// RGBA32F chain of its height), and a solid height baked at upload (height_resolution^2
// RGBA32F with its chain). Decal geometry is checked as it is built (passes/decal).
void checkSceneFitsDevice(const Scene& scene, const DeviceLimits& limits);

} // namespace texel
