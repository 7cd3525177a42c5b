// Displaced closed meshes (technique = "displacement") have no cracks or dropped patches: in the
// "facing" view (front faces green, back faces red) no back face and no hole shows, at uniform
// levels and at adaptive levels that vary across a grazing close-up, for function fields and a
// height image; culling on or off draws the same image; the check itself sees back faces, and
// the u seam is closed by construction.
#include "engine/io/save_image.h"
#include "tests/conformance/displacement_scenes.h"

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace texel::test {
namespace {

// In the "facing" view (front green, back red): back-face pixels and holes in the coverage
// (background pixels the border's background cannot reach).
struct Watertightness {
    uint64_t covered = 0, backFaces = 0, holes = 0;
    // Back-face pixels with another one among their 8 neighbours: a crack along an edge is a
    // line of them, while a lone one is where a silhouette's front and back triangles meet at
    // equal depth (the depth test may pick either there).
    uint64_t clustered = 0;
};

Watertightness watertightness(const ImageData& hdr) {
    const uint32_t w = hdr.width, h = hdr.height;
    const std::vector<bool> covered = coverage(hdr);
    Watertightness out;
    std::vector<bool> outside(size_t(w) * h, false);
    std::vector<std::pair<uint32_t, uint32_t>> stack;
    for (uint32_t x = 0; x < w; ++x)
        stack.push_back({x, 0}), stack.push_back({x, h - 1});
    for (uint32_t y = 0; y < h; ++y)
        stack.push_back({0, y}), stack.push_back({w - 1, y});
    while (!stack.empty()) {
        auto [x, y] = stack.back();
        stack.pop_back();
        const size_t i = size_t(y) * w + x;
        if (covered[i] || outside[i]) continue;
        outside[i] = true;
        if (x > 0) stack.push_back({x - 1, y});
        if (y > 0) stack.push_back({x, y - 1});
        if (x + 1 < w) stack.push_back({x + 1, y});
        if (y + 1 < h) stack.push_back({x, y + 1});
    }
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!covered[i]) {
                out.holes += !outside[i];
                continue;
            }
            ++out.covered;
            const glm::vec3 c = hdrAt(hdr, x, y);
            out.backFaces += c.r > 0.5f;
        }
    for (uint32_t y = 1; y + 1 < h; ++y)
        for (uint32_t x = 1; x + 1 < w; ++x) {
            if (!(hdrAt(hdr, x, y).r > 0.5f)) continue;
            bool neighbour = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    neighbour |= (dx || dy) && hdrAt(hdr, x + dx, y + dy).r > 0.5f;
            out.clustered += neighbour;
        }
    return out;
}

void print(const std::string& what, const Watertightness& w) {
    std::printf("[ measured ] %s: %llu covered pixels, %llu back-face (%llu clustered), %llu "
                "holes\n",
                what.c_str(), (unsigned long long)w.covered, (unsigned long long)w.backFaces,
                (unsigned long long)w.clustered, (unsigned long long)w.holes);
}

// A closed mesh seen from outside shows only front faces; a crack between patches (or a
// patch culled while visible) shows the back faces behind it, or the background.
TEST_F(Displacement, ClosedMeshesHaveNoCracksAtAnyLevel) {
    struct Shape {
        const char* name;
        const char* material;
    };
    const Shape shapes[] = {
        {"sphere", "height = \"sine\"\nuv_scale = [8.0, 4.0]\nheight_scale = 0.2\n"
                   "height_bias = -0.5\n"},
        {"torus", "height = \"box\"\nuv_scale = [12.0, 4.0]\nheight_scale = 0.08\n"},
    };
    struct View {
        const char* name;
        glm::vec3 position, target;
        float fov;
    };
    // The close-up grazes the surface, so edge levels run from the maximum near the camera to
    // a few at the far side (adaptive levels that differ across the screen); levels from the
    // screen-space error also differ between flat and curved parts.
    const View views[] = {{"whole", {0.6f, 1.2f, 3.2f}, {0, 0, 0}, 40},
                          {"close-up", {0.35f, 1.05f, 0.9f}, {-0.6f, -0.2f, -0.9f}, 70}};
    const char* levels[] = {"tess_uniform_level = 1.0\n", "tess_uniform_level = 2.0\n",
                            "tess_uniform_level = 5.0\n", "tess_uniform_level = 16.0\n",
                            "tess_edge_pixels = 3.0\n",   "tess_edge_pixels = 12.0\n",
                            "tess_error_pixels = 0.3\n"};
    // The camera is a value of each frame (FrameRenderer::setCamera, as texel-view's orbit): one
    // renderer culled and one not for each shape and level draw both views, the pipelines built
    // once for both (they were most of this test's time).
    RenderRequest request;
    request.readHdr = true;
    for (const Shape& s : shapes)
        for (const char* level : levels) {
            const std::string material = std::string(s.material) + level +
                                         "displacement_view = \"facing\"\ntess_patches = 12\n";
            const auto sceneOf = [&](const View& v, const std::string& more) {
                return sceneFromText(sceneText(cameraText(v.position, v.target, v.fov),
                                               meshText(s.name, material + more), 128),
                                     "displacement_cracks");
            };
            FrameRenderer culledRenderer(ctx(), allocator(), sceneOf(views[0], ""));
            FrameRenderer unculledRenderer(ctx(), allocator(),
                                           sceneOf(views[0], "displacement_cull = false\n"));
            for (const View& v : views) {
                const Camera camera = sceneOf(v, "").camera;
                culledRenderer.setCamera(camera);
                unculledRenderer.setCamera(camera);
                const RenderResult culled = culledRenderer.render(request),
                                   unculled = unculledRenderer.render(request);
                const Watertightness w = watertightness(culled.hdr);
                std::string levelText(level);
                levelText.pop_back();
                print(std::string(s.name) + " " + v.name + ", " + levelText, w);
                EXPECT_GT(w.covered, 2000u);
                EXPECT_EQ(w.clustered, 0u) << s.name << " " << v.name << " " << level;
                EXPECT_LE(w.backFaces, 4u) << s.name << " " << v.name << " " << level;
                // The torus's hole is background enclosed by the torus: only the sphere has none.
                if (std::string(s.name) == "sphere") {
                    EXPECT_EQ(w.holes, 0u) << v.name << " " << level;
                }
                // Culling only drops what cannot be seen.
                EXPECT_EQ(culled.hdr.bytes, unculled.hdr.bytes)
                    << "culling changed the image: " << s.name << " " << v.name << " " << level;
            }
        }
}

// The check above sees back faces: a plane seen from below is all back face. And the seams
// are closed by construction (u = 1 is evaluated as u = 0): a sphere tiled 8.5 times around,
// whose height field jumps there, stays closed by both paths (seen from the seam's side).
TEST_F(Displacement, FacingViewSeesBackFacesAndSeamsAreClosed) {
    const RenderResult below =
        render(sceneText(cameraText({0.3f, -2.0f, 0.4f}, {0, 0, 0}, 60),
                         meshText("plane", "height = \"dome\"\nheight_scale = 0.1\n"
                                           "displacement_view = \"facing\"\n"),
                         96),
               "displacement_below");
    const Watertightness b = watertightness(below.hdr);
    print("plane seen from below", b);
    EXPECT_GT(b.covered, 1000u);
    EXPECT_EQ(b.backFaces, b.covered);

    const std::string camera = cameraText({0.6f, 1.2f, -3.2f}, {0, 0, 0}, 40);
    const std::string material = "height = \"sine\"\nuv_scale = [8.5, 4.0]\nheight_scale = "
                                 "0.2\nheight_bias = -0.5\ndisplacement_view = \"facing\"\n";
    for (const char* path : {"tessellation", "vertex"}) {
        const RenderResult r = render(
            sceneText(camera,
                      meshText("sphere", material + "displacement_path = \"" + path + "\"\n"), 128),
            "displacement_seam");
        const Watertightness w = watertightness(r.hdr);
        print(std::string("sphere tiled 8.5 times around, seen at the seam, ") + path, w);
        EXPECT_EQ(w.clustered, 0u) << path;
        EXPECT_LE(w.backFaces, 4u) << path;
        EXPECT_EQ(w.holes, 0u) << path;
    }
}

// A height image (smooth random gray texels, read with explicit levels of detail where vertices are
// made, a different level per patch edge) keeps the sphere closed too, at uniform and adaptive
// levels; culling (frustum only, for images) draws the same image as none.
TEST_F(Displacement, HeightImageKeepsTheSurfaceClosed) {
    // Random values on an 8 x 8 grid, interpolated bilinearly (periodic) to 64 x 64 texels:
    // rough, but without spikes that would fold the surface over itself at coarse levels.
    ImageData gray = ImageData::make(64, 64, 1, PixelType::U8, ColorSpace::Linear);
    std::mt19937 rng(9);
    float grid[8][8];
    for (auto& row : grid)
        for (float& v : row)
            v = float(rng() % 256);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            const float fx = x / 8.0f, fy = y / 8.0f;
            const int x0 = int(fx), y0 = int(fy);
            const float ax = fx - x0, ay = fy - y0;
            const float v =
                (1 - ay) * ((1 - ax) * grid[y0][x0] + ax * grid[y0][(x0 + 1) % 8]) +
                ay * ((1 - ax) * grid[(y0 + 1) % 8][x0] + ax * grid[(y0 + 1) % 8][(x0 + 1) % 8]);
            gray.bytes[y * 64 + x] = std::byte(uint8_t(v));
        }
    const std::filesystem::path file = testOutputDir() / "displacement_height.png";
    std::filesystem::create_directories(file.parent_path());
    saveImage(file, gray);
    // The last: range levels (tess_error_bound = "range", the min-max chain's bound per edge).
    const char* levels[] = {"tess_uniform_level = 3.0\n", "tess_edge_pixels = 2.0\n",
                            "tess_edge_pixels = 10.0\n", "tess_error_pixels = 1.0\n"};
    const std::string camera = cameraText({0.35f, 1.05f, 0.9f}, {-0.6f, -0.2f, -0.9f}, 70);
    for (const char* path : {"tessellation", "vertex"})
        for (const char* level : levels) {
            // The vertex path reads neither the levels nor culling (setting them is an error).
            const bool vertex = std::string(path) == "vertex";
            if (vertex && level != levels[0]) continue;
            const std::string material = "height = \"" + file.string() +
                                         "\"\nuv_scale = [2.0, 1.0]\nheight_scale = 0.15\n"
                                         "height_bias = -0.5\ndisplacement_view = \"facing\"\n"
                                         "displacement_path = \"" +
                                         path + "\"\n" + (vertex ? "" : level);
            const RenderResult culled =
                render(sceneText(camera, meshText("sphere", material), 128), "displacement_image");
            const RenderResult unculled =
                render(sceneText(camera,
                                 meshText("sphere",
                                          material + (vertex ? "" : "displacement_cull = false\n")),
                                 128),
                       "displacement_image");
            const Watertightness w = watertightness(culled.hdr);
            std::string levelText(vertex ? "its default vertex_grid\n" : level);
            levelText.pop_back();
            print(std::string("sphere with a height image, ") + path + ", " + levelText, w);
            EXPECT_GT(w.covered, 2000u);
            EXPECT_EQ(w.clustered, 0u) << path << " " << level;
            EXPECT_LE(w.backFaces, 4u) << path << " " << level;
            EXPECT_EQ(w.holes, 0u) << path << " " << level;
            EXPECT_EQ(culled.hdr.bytes, unculled.hdr.bytes) << path << " " << level;
        }
}

} // namespace
} // namespace texel::test
