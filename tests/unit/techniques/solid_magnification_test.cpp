// The baked solid volume's level-0 choice (passes/material/solid_magnification.h): the bound
// against the largest one-pixel difference of the object-space point, in level-0 texels, that a
// rasterizer takes over the plane's pixels, for random cameras, plane transforms and
// resolutions. Whenever the bound says "magnified", no pixel may have a level of detail above 0;
// and it must say so for the peer's texture3d quad (texel-bench-solid), or the cheap path is
// lost where it matters.
#include "engine/render/view_camera.h"
#include "passes/material/solid_magnification.h"
#include "tests/unit/techniques/plane_hit.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>

namespace texel {
namespace {

ViewCamera camera(glm::vec3 eye, glm::vec3 target, float fovDegrees, float aspect) {
    glm::mat4 projection = glm::perspective(glm::radians(fovDegrees), aspect, 0.05f, 100.0f);
    projection[1][1] *= -1.0f; // Vulkan's y down
    return {glm::lookAt(eye, target, glm::vec3(0, 1, 0)), projection, eye, 100.0f};
}

// The plane shape's bounds: x, z in [-1, 1], y = 0.
const Bounds kPlane{glm::vec3(-1, 0, -1), glm::vec3(1, 0, 1)};

using test::planeHit;

// The largest one-pixel difference, in texels, at the pixels whose centre sees the plane inside
// its bounds (the differences reach one pixel past it, as a 2x2 quad's helpers do).
double largestTexelsPerPixel(const ViewCamera& view, VkExtent2D e, const glm::mat4& model,
                             float texelsPerUnit) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(view.viewProj()) * glm::dmat4(model));
    double largest = 0;
    for (uint32_t py = 0; py < e.height; ++py)
        for (uint32_t px = 0; px < e.width; ++px) {
            const auto c = planeHit(inverse, e, px + 0.5, py + 0.5);
            if (!c || std::abs(c->x) > 1 || std::abs(c->z) > 1) continue;
            for (const auto& n : {planeHit(inverse, e, px + 1.5, py + 0.5),
                                  planeHit(inverse, e, px + 0.5, py + 1.5)})
                if (n) largest = std::max(largest, glm::length(*n - *c) * texelsPerUnit);
        }
    return largest;
}

TEST(SolidMagnification, NeverSaysMagnifiedWhereAPixelIsMinified) {
    std::mt19937 random(20);
    std::uniform_real_distribution<float> unit(-1, 1), fov(25, 100), logTpu(-2, 5), scale(0.3f, 3);
    const VkExtent2D extent{160, 90};
    int magnified = 0, cases = 300;
    double worstMagnified = 0, loosest = 1e9;
    for (int i = 0; i < cases; ++i) {
        const glm::vec3 eye(3 * unit(random), 3 * unit(random), 3 * unit(random) + 0.2f);
        const ViewCamera view =
            camera(eye, glm::vec3(0.3f * unit(random), 0.3f * unit(random), 0), fov(random),
                   float(extent.width) / float(extent.height));
        glm::mat4 model = glm::rotate(glm::mat4(1.0f), 3.0f * unit(random),
                                      glm::normalize(glm::vec3(unit(random), unit(random), 1)));
        model = glm::scale(model, glm::vec3(scale(random), 1, scale(random)));
        // Texels per unit 0.25..32: at 160x90 pixels the plane is magnified for the small ones.
        const float texels = std::exp2(logTpu(random));
        const double exact = largestTexelsPerPixel(view, extent, model, texels);
        if (solidVolumeMagnified(view, extent, model, kPlane, texels)) {
            ++magnified;
            worstMagnified = std::max(worstMagnified, exact);
            EXPECT_LE(exact, 1.0) << "case " << i << ": the bound says magnified";
        } else if (exact > 0) {
            loosest = std::min(loosest, exact); // magnified somewhere the bound gave up
        }
    }
    std::printf("%d of %d cases magnified by the bound, their largest texels a pixel %.3f; the "
                "smallest ratio the bound did not call magnified %.3f\n",
                magnified, cases, worstMagnified, loosest);
    EXPECT_GT(magnified, cases / 20) << "the bound never fires";
}

TEST(SolidMagnification, ThePeersTexture3dQuadIsMagnifiedAndFarOrCurvedOnesAreNot) {
    const VkExtent2D extent{1280, 720};
    const float aspect = 1280.0f / 720.0f;
    const double a = glm::radians(15.0);
    const glm::vec3 eye(float(2.5 * std::sin(a)), 0, float(2.5 * std::cos(a)));
    const ViewCamera view = camera(eye, glm::vec3(0), 60, aspect);
    // texel-bench-solid's quad: the plane turned to face +z, 128^3 over [-1, 1]^3.
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0));
    const double exact = largestTexelsPerPixel(view, {320, 180}, model, 64.0f) / 4.0;
    std::printf("the peer's quad: %.3f texels a pixel at most (1280x720)\n", exact);
    EXPECT_TRUE(solidVolumeMagnified(view, extent, model, kPlane, 64.0f));
    // The same volume at 256^3 seen from 10 units: minified, not claimed.
    const ViewCamera far = camera(glm::vec3(0, 0, 10), glm::vec3(0), 60, aspect);
    EXPECT_FALSE(solidVolumeMagnified(far, extent, model, kPlane, 128.0f));
    // A mesh with thickness (a sphere's bounds): never.
    EXPECT_FALSE(solidVolumeMagnified(view, extent, glm::mat4(1.0f),
                                      Bounds{glm::vec3(-1), glm::vec3(1)}, 1.0f));
    // An orthographic projection: not handled, so not claimed.
    ViewCamera ortho = view;
    ortho.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
    EXPECT_FALSE(solidVolumeMagnified(ortho, extent, model, kPlane, 1.0f));
}

} // namespace
} // namespace texel
