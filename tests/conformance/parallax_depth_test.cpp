// Depth correction (parallax_depth = true): the depth pom and relief write is the hit's, and a
// relief carved below its mesh meets another surface where the exact trace says it does.
//  - The depth buffer, turned back into view distance with the documented perspective (near,
//    far from the scene; depth = far (z - near) / (z (far - near))), against the distance of the
//    reference's hit along the camera's forward axis.
//  - A flat floor at half the relief's depth (y = -0.05, forward technique, white, ambient 1)
//    under the relief plane: the floor shows wherever the reference's ray meets it before the
//    relief (the box field's carved surroundings), the relief elsewhere; without depth
//    correction the mesh at y = 0 hides the floor everywhere.
#include "tests/conformance/parallax_reference.h"

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxDepth : public GpuTest {};

RenderResult renderWithDepth(Context& ctx, Allocator& allocator, const Scene& scene) {
    FrameRenderer renderer(ctx, allocator, scene);
    RenderRequest request;
    request.readHdr = true;
    request.readDepth = true;
    return renderer.render(request);
}

// Distance along the camera's forward axis of a depth-buffer value.
double viewDistance(const Camera& c, double depth) {
    const double n = c.near, f = c.far;
    return f * n / (f - depth * (f - n));
}

TEST_F(ParallaxDepth, HitDepthAndIntersectionWithFloorMatchTrace) {
    View view;
    view.degrees = 60.0;
    view.height = "box";
    view.heightScale = 0.1;
    view.heightBias = -1.0; // carved below the mesh: the boxes' tops are at y = 0
    const std::string floor = "\n[[mesh]]\nshape = \"plane\"\ntranslate = [0.0, -0.05, 0.0]\n"
                              "[mesh.material]\ntechnique = \"forward\"\ntexture = \"white\"\n"
                              "ambient = 1.0\nspecular = 0.0\n";
    const Scene refScene =
        loadSceneText(planeScene(view, "relief", ""), "parallax_depth_ref", testOutputDir());
    const ref::HeightSurface surface = surfaceOf(view, ref::builtinHeight("box"), 1.0 / 1024.0);
    const std::vector<PixelRef> pixels = referencePixels(refScene, surface, view.uvScale);
    ASSERT_GT(pixels.size(), 4000u);
    const Camera& cam = refScene.camera;
    const glm::dvec3 forward = glm::normalize(glm::dvec3(cam.target - cam.position));
    size_t floorWins = 0;
    std::vector<bool> wantFloor;
    for (const PixelRef& p : pixels) {
        const Ray r = pixelRay(cam, kSize, kSize, p.x, p.y);
        const double tFloor = (-0.05 - double(r.origin.y)) / double(r.direction.y);
        wantFloor.push_back(tFloor < p.hit.t);
        floorWins += wantFloor.back();
    }
    for (const char* m : {"pom", "relief"})
        for (bool correct : {false, true}) {
            // The scene text ends in [output]: the floor mesh goes before it.
            std::string text = planeScene(view, m,
                                          std::string("parallax_view = \"hit\"\nparallax_depth = ") +
                                              (correct ? "true" : "false"));
            const size_t at = text.find("\n[output]");
            const std::string withFloor = text.substr(0, at) + floor + text.substr(at);
            const RenderResult alone = renderWithDepth(
                ctx(), allocator(),
                loadSceneText(text, "parallax_depth_alone", testOutputDir()));
            const RenderResult both = renderWithDepth(
                ctx(), allocator(),
                loadSceneText(withFloor, "parallax_depth_floor", testOutputDir()));
            double depthErr = 0, depthMax = 0;
            size_t wrong = 0;
            for (size_t i = 0; i < pixels.size(); ++i) {
                const PixelRef& p = pixels[i];
                const double z =
                    viewDistance(cam, alone.depth.data<float>()[p.y * kSize + p.x]);
                const double want = glm::dot(p.hit.position - glm::dvec3(cam.position), forward);
                depthErr += std::abs(z - want);
                depthMax = std::max(depthMax, std::abs(z - want));
                const bool gpuFloor = texelOf(both.hdr, p.x, p.y).r > 0.5; // white floor
                wrong += gpuFloor != wantFloor[i];
            }
            const double mean = depthErr / double(pixels.size());
            const double rate = double(wrong) / double(pixels.size());
            std::printf("[ measured ] %-6s depth correction %-3s: view-distance error mean %.5f "
                        "max %.4f (relief 0.1 deep); floor shows in %zu of %zu px in the "
                        "reference, mismatch %.2f %%\n",
                        m, correct ? "on" : "off", mean, depthMax, floorWins, pixels.size(),
                        100.0 * rate);
            if (correct) {
                EXPECT_LT(mean, 0.001) << m;
                EXPECT_LT(rate, 0.02) << m;
            } else {
                // The mesh's depth: off by up to the relief's depth, and the floor never shows.
                EXPECT_GT(rate, 0.9 * double(floorWins) / double(pixels.size())) << m;
            }
        }
}

} // namespace
} // namespace texel::test
