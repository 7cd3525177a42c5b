#include "tools/texel-view/viewer_screenshots.h"

#include "engine/io/save_image.h"

#include <cstdio>
#include <utility>

namespace texel {
namespace {

ImageData swapRedBlue(ImageData img) {
    uint8_t* p = img.data<uint8_t>();
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        std::swap(p[i * 4], p[i * 4 + 2]);
    return img;
}

} // namespace

void writeScreenshots(ImageData image, VkFormat format,
                      const std::vector<std::filesystem::path>& paths, uint32_t frame) {
    if (format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM)
        image = swapRedBlue(std::move(image));
    for (const std::filesystem::path& path : paths) {
        saveImage(path, image); // atomic: a temporary renamed over the target
        std::printf("texel-view: screenshot %s (frame %u)\n", path.string().c_str(), frame);
    }
    std::fflush(stdout);
}

} // namespace texel
