#pragma once
// The viewer's screenshots: the frame as shown (panel included), read back from the swapchain
// image, written as PNG files.
#include "engine/core/image_data.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace texel {

// `image` holds the swapchain image's bytes in `format`'s channel order (BGRA formats are
// swapped to RGBA here); each of `paths` is written atomically (a temporary renamed over it)
// and its name printed with `frame`.
void writeScreenshots(ImageData image, VkFormat format,
                      const std::vector<std::filesystem::path>& paths, uint32_t frame);

} // namespace texel
