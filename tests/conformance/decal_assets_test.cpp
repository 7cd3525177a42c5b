// docs/scenes/detail-methods-image.toml (the README's picture: detail polygons traced from
// castell_wall's height map, texture mapping and bump mapping of the same image, a projected
// decal of it) renders validation-clean at a quarter of its size, and the detail polygons show:
// without them most of the left panel's pixels change. (The traced outline of that image is
// measured against the image itself in tests/unit/techniques/outline_trace_test.cpp.)
#include "engine/scene/scene_loader.h"
#include "tests/conformance/decal_reference.h"

#include <cstring>

namespace texel::test {
namespace {

class DecalAssets : public GpuTest {};

TEST_F(DecalAssets, DetailMethodsImageSceneFileRenders) {
    TEXEL_REQUIRE_ASSETS();
    const Scene scene =
        loadScene((sourceDir() / "docs" / "scenes" / "detail-methods-image.toml").string(),
                  {"output.width=160", "output.height=90"});
    ASSERT_EQ(scene.decals.size(), 2u);
    Scene bare = scene;
    bare.decals.erase(bare.decals.begin()); // the detail polygons
    const RenderResult with = decal::render(ctx(), allocator(), scene);
    const RenderResult without = decal::render(ctx(), allocator(), bare);
    saveImage(testOutputDir() / "detail_methods_image_scene.png", with.display);
    // The left panel spans about x in [33, 61], y in [24, 58] of the 160 x 90 image.
    int changed = 0, pixels = 0;
    for (uint32_t y = 30; y < 52; ++y)
        for (uint32_t x = 38; x < 57; ++x, ++pixels)
            changed += std::memcmp(with.display.data<uint8_t>() + 4 * (y * 160 + x),
                                   without.display.data<uint8_t>() + 4 * (y * 160 + x), 4) != 0;
    std::printf("[ measured ] detail-methods-image: %d of %d pixels of the left panel change "
                "with its detail polygons\n",
                changed, pixels);
    EXPECT_GT(changed, pixels / 2);
}

} // namespace
} // namespace texel::test
