// The display format alone: a frame tonemapped into B8G8R8A8_SRGB (what texel-view's swapchain
// is on lavapipe's X11 surface) against the same frame into R8G8B8A8_SRGB (texel-render's),
// channels swapped back. Both attachments are sRGB-encoded on store by the device, so the bytes
// should agree; where they do not, the window cannot show texel-render's picture (issue 22,
// "the window is not always the offscreen image").
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <cstdlib>

namespace texel::test {
namespace {

class DisplayFormat : public GpuTest {};

ImageData renderAs(Context& ctx, Allocator& allocator, const Scene& scene, VkFormat format) {
    FrameRenderer renderer(ctx, allocator, scene, format);
    ImageData image = renderer.render().display;
    if (format == VK_FORMAT_B8G8R8A8_SRGB) {
        uint8_t* p = image.data<uint8_t>();
        for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
            std::swap(p[i * 4], p[i * 4 + 2]);
    }
    return image;
}

TEST_F(DisplayFormat, BgraAndRgbaTargetsHoldTheSameBytes) {
    for (const char* name : {"normal", "parallax-wall"}) {
        Scene scene = loadScene(name, {"output.width=160", "output.height=90"});
        checkTechniques(scene);
        const ImageData rgba = renderAs(ctx(), allocator(), scene, VK_FORMAT_R8G8B8A8_SRGB);
        const ImageData bgra = renderAs(ctx(), allocator(), scene, VK_FORMAT_B8G8R8A8_SRGB);
        size_t differ = 0;
        int largest = 0;
        for (size_t i = 0; i < rgba.bytes.size(); ++i) {
            const int d = std::abs(int(rgba.data<uint8_t>()[i]) - int(bgra.data<uint8_t>()[i]));
            differ += d != 0;
            largest = std::max(largest, d);
        }
        std::printf("[ measured ] %s at 160x90: %zu of %zu bytes differ, largest by %d/255\n",
                    name, differ, rgba.bytes.size(), largest);
        EXPECT_EQ(differ, 0u) << name;
    }
}

} // namespace
} // namespace texel::test
