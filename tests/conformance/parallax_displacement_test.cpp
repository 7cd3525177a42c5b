// The second GPU path: pom and relief with depth correction against the tessellated
// displacement of the same height field (issue 10). Both draw the surface the material
// describes, P + F(s) N with F = height_scale (h + height_bias), one by tracing each pixel's ray
// in a fragment shader, the other by moving generated vertices; neither reads the other's code.
// With parallax_depth the relief is also lit at its hit, so both frames should agree:
//  - the depth buffers, as view distances, within the tessellation's chord error plus the
//    search's error;
//  - the lit images (white texture, one directional light, no shadows): the normal at the hit
//    is the field's (bump's N~) in both.
// Compared away from silhouettes: pixels where the displaced surface's depth bends sharply
// (the second difference of its view distance along x or y) are occlusion edges, where one pixel
// of position error is a large difference in either path; they are counted and left out.
#include "engine/io/save_image.h"
#include "tests/conformance/parallax_reference.h"

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxDisplacement : public GpuTest {};

struct Agreement {
    size_t inside = 0, compared = 0, edges = 0; // inside: hits within the displaced mesh
    double depthMean = 0, depthP95 = 0, colourRmse = 0, colourP95 = 0;
};

Agreement compare(const Scene& scene, const std::vector<PixelRef>& pixels,
                  const RenderResult& displaced, const RenderResult& traced) {
    auto z = [&](const RenderResult& r, uint32_t x, uint32_t y) {
        return viewDistance(scene.camera, r.depth.data<float>()[y * kSize + x]);
    };
    Agreement a;
    std::vector<double> depth, colour;
    double sq = 0;
    for (const PixelRef& p : pixels) {
        // Rays that pass the plane's edge before meeting the field: the displaced mesh ends
        // there (its outline), the traced relief does not.
        if (p.x == 0 || p.y == 0 || std::abs(p.hit.position.x) > 0.95 ||
            std::abs(p.hit.position.z) > 0.95)
            continue;
        ++a.inside;
        // 1 / z is affine across a plane's pixels, so its second difference measures bending
        // alone (z's own would also grow with perspective at grazing angles); times z^2 it is
        // in view-distance units.
        auto w = [&](uint32_t x, uint32_t y) { return 1.0 / z(displaced, x, y); };
        const double zz = z(displaced, p.x, p.y) * z(displaced, p.x, p.y);
        const double bendX = std::abs(w(p.x - 1, p.y) + w(p.x + 1, p.y) - 2 * w(p.x, p.y)) * zz;
        const double bendY = std::abs(w(p.x, p.y - 1) + w(p.x, p.y + 1) - 2 * w(p.x, p.y)) * zz;
        // The sine field's curvature bends it by up to ~3e-3 a pixel at 60 degrees; an
        // occlusion edge by the depth of what it hides: left out from a fifth of the relief's.
        if (std::max(bendX, bendY) > 2e-2) {
            ++a.edges;
            continue;
        }
        depth.push_back(std::abs(z(traced, p.x, p.y) - z(displaced, p.x, p.y)));
        const glm::dvec3 d = glm::dvec3(texelOf(traced.hdr, p.x, p.y)) -
                             glm::dvec3(texelOf(displaced.hdr, p.x, p.y));
        colour.push_back(glm::length(d) / std::sqrt(3.0));
        sq += glm::dot(d, d) / 3.0;
    }
    a.compared = depth.size();
    if (depth.empty()) return a;
    for (double d : depth)
        a.depthMean += d / double(depth.size());
    a.depthP95 = percentile(depth, 0.95);
    a.colourRmse = std::sqrt(sq / double(depth.size()));
    a.colourP95 = percentile(colour, 0.95);
    return a;
}

TEST_F(ParallaxDisplacement, ReliefAndPomMatchTessellatedDisplacement) {
    for (const char* field : {"sine", "box"})
        for (double degrees : {30.0, 60.0}) {
            View view;
            view.degrees = degrees;
            view.height = field;
            view.heightScale = 0.1;
            view.heightBias = -1.0; // carved below the mesh, as relief maps are
            const std::vector<std::string> white = {"material.texture=white"};
            // 16² patches at level 32: 512 segments across the plane, four to a pixel at 128².
            const Scene displacedScene = loadSceneText(
                planeScene(view, "displacement", "tess_patches = 16\ntess_uniform_level = 32\n"),
                "parallax_displacement", testOutputDir(), white);
            const RenderResult displaced = renderWithDepth(ctx(), allocator(), displacedScene);
            const ref::HeightSurface surface =
                surfaceOf(view, ref::builtinHeight(field), 1.0 / 1024.0);
            const std::vector<PixelRef> pixels =
                referencePixels(displacedScene, surface, view.uvScale);
            ASSERT_GT(pixels.size(), 4000u);
            for (const char* m : {"pom", "relief"}) {
                const Scene tracedScene = loadSceneText(
                    planeScene(view, m, "parallax_depth = true\nparallax_steps = 64\n"),
                    "parallax_traced", testOutputDir(), white);
                const RenderResult traced = renderWithDepth(ctx(), allocator(), tracedScene);
                const Agreement a = compare(displacedScene, pixels, displaced, traced);
                std::printf(
                    "[ measured ] %-6s vs tessellated displacement, %s field at %2.0f deg: %zu px "
                    "compared (%zu at occlusion edges left out); view distance |diff| mean "
                    "%.2e, p95 %.2e (relief depth 0.1); lit colour RMSE %.2e, p95 %.2e\n",
                    m, field, degrees, a.compared, a.edges, a.depthMean, a.depthP95, a.colourRmse,
                    a.colourP95);
                // Measured: occlusion edges are 0-8 % of the compared pixels; view distances agree
                // to 1.5e-5 - 7e-5 at the 95th percentile, colours to an RMSE of 1e-5 - 1.3e-4.
                // The bounds: edges under 12 %; 0.5 % of the relief's depth (a wrong field, offset
                // or sign is off by a good part of the whole 0.1), above the tessellation's chord
                // error (512 segments over the 2 periods) and the depth buffer's resolution; an
                // RMSE of 2e-3 (a wrong normal at the hit changes the diffuse term by 1e-2 or
                // more).
                const std::string what =
                    std::string(m) + " " + field + " " + std::to_string(degrees);
                EXPECT_GT(a.inside, pixels.size() * 3 / 4) << what;
                EXPECT_LT(a.edges, a.inside * 12 / 100) << what;
                EXPECT_LT(a.depthP95, 5e-4) << what;
                EXPECT_LT(a.colourRmse, 2e-3) << what;
                if (::testing::Test::HasFailure()) {
                    saveImage(testOutputDir() /
                                  ("parallax_vs_displacement_" + std::string(m) + ".png"),
                              traced.display);
                    saveImage(testOutputDir() / "parallax_vs_displacement_displaced.png",
                              displaced.display);
                }
            }
        }
}

} // namespace
} // namespace texel::test
