// Work that decals share is done once per file, not once per decal (issue 25: 100 decals on a
// 14 MB OBJ read it 100 times, 63 s against 3.2 s for one; 2,000 traced decals traced their one
// outline 2,000 times): the DecalRenderer builds each target mesh once per OBJ file or shape
// (two [[mesh]] entries of one file share it) and makes each outline once per (pattern,
// outline, threshold, tolerance).
#include "engine/render/gpu_scene.h"
#include "engine/scene/scene_loader.h"
#include "passes/decal/decal_renderer.h"
#include "passes/technique.h"
#include "tests/harness/gpu_test.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace texel::test {
namespace {

namespace fs = std::filesystem;

class DecalSharedWork : public GpuTest {};

TEST_F(DecalSharedWork, EachMeshFileBuiltAndEachOutlineMadeOnce) {
    const fs::path dir =
        fs::temp_directory_path() / ("texel_decal_once_" + std::to_string(getpid()));
    fs::create_directories(dir);
    // A 1 x 1 square of two triangles with uv, facing +z.
    std::ofstream(dir / "square.obj") << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                         "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    std::string text = "[[mesh]]\nfile = \"square.obj\"\n[[mesh]]\nfile = \"square.obj\"\n"
                       "translate = [2, 0, 0]\n[[mesh]]\nshape = \"plane\"\n";
    // 12 traced dome decals over the three meshes, 6 hull ones, 2 traced at another threshold.
    for (int i = 0; i < 20; ++i) {
        const std::string outline = i < 12   ? "outline = \"traced\"\n"
                                    : i < 18 ? "outline = \"hull\"\n"
                                             : "outline = \"traced\"\noutline_threshold = 0.25\n";
        text += "[[decal]]\nmesh = " + std::to_string(i % 3) +
                "\nuv = [0.5, 0.5]\nsize = [0.3, 0.3]\npattern = \"dome\"\n" + outline;
    }
    text += "[output]\nwidth = 32\nheight = 32\n";
    std::ofstream(dir / "scene.toml") << text;
    Scene scene = loadScene((dir / "scene.toml").string(), {});
    checkTechniques(scene);
    const GpuScene gpu(ctx(), allocator(), scene);
    SamplerCache samplers(ctx());
    const DecalRenderer decals(ctx(), allocator(), samplers, gpu, FrameVariant{});
    std::printf("[ counts   ] %zu decals: %zu meshes built, %zu outlines made\n",
                scene.decals.size(), decals.meshesBuilt(), decals.outlinesMade());
    EXPECT_EQ(decals.meshesBuilt(), 2u) << "square.obj once, the plane once";
    EXPECT_EQ(decals.outlinesMade(), 3u) << "traced at 1/2, hull, traced at 1/4";
    fs::remove_all(dir);
}

} // namespace
} // namespace texel::test
