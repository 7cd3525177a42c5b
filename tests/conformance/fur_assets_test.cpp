// Fur on a mesh without uv (../shared/assets/meshes/bunny.obj; skipped without it): strands
// placed by the box projection of the object position (fur_coordinates = "object") grow around
// the whole bunny — its fur covers every pixel the bare bunny covers and a margin beyond — and
// the uv placement is refused with one line naming the mesh.
#include "engine/core/error.h"
#include "engine/scene/scene_loader.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class FurAssets : public GpuTest {};

std::string bunnyScene(const std::string& material) {
    return R"(
[camera]
position = [-1.6, 1.0, 2.2]
target = [0.0, 0.5, 0.0]
fov = 38
[[mesh]]
file = ")" +
           (assetsDir() / "meshes" / "bunny.obj").string() +
           R"("
scale = [0.11, 0.11, 0.11]
[mesh.material]
texture = "white"
ambient = 1.0
specular = 0.0
)" + material +
           R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

TEST_F(FurAssets, BunnyWithoutUvGrowsFurByObjectCoordinates) {
    TEXEL_REQUIRE_ASSETS();
    const auto render = [&](const std::string& material) {
        return renderHdr(ctx(), allocator(),
                         loadSceneText(bunnyScene(material), "fur_bunny", testOutputDir()));
    };
    const ImageData bare = render("");
    const ImageData fur = render("technique = \"fur\"\nfur_coordinates = \"object\"\n"
                                 "fur_length = 0.9\nfur_density = 14\nfur_ao = 0.0\n"
                                 "fur_self_shadow = 0.0");
    uint32_t bareCovered = 0, furCovered = 0, lost = 0;
    for (uint32_t y = 0; y < bare.height; ++y)
        for (uint32_t x = 0; x < bare.width; ++x) {
            const bool b = hdrTexel(bare, x, y).r > 0.5, f = hdrTexel(fur, x, y).r > 0.05;
            bareCovered += b, furCovered += f, lost += b && !f;
        }
    std::printf("[ measured ] bunny: %u pixels bare, %u with fur (+%.1f %%), %u bare pixels "
                "not covered by the fur\n",
                bareCovered, furCovered, 100.0 * (double(furCovered) / bareCovered - 1.0), lost);
    EXPECT_EQ(lost, 0u);
    EXPECT_GT(furCovered, bareCovered + bareCovered / 20) << "the fur should add 5 % at least";
}

TEST_F(FurAssets, UvPlacementOnAMeshWithoutUvIsAnInputError) {
    TEXEL_REQUIRE_ASSETS();
    try {
        renderHdr(
            ctx(), allocator(),
            loadSceneText(bunnyScene("technique = \"fur\""), "fur_bunny_uv", testOutputDir()));
        ADD_FAILURE() << "the bunny's missing uv was accepted";
    } catch (const InputError& e) {
        std::printf("[ message ] %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("fur_coordinates"), std::string::npos);
    }
}

} // namespace
} // namespace texel::test
