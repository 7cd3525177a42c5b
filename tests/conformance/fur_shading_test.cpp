// The fur's Kajiya-Kay shading (passes/fur) on lavapipe against CPU references written from its
// model (fur_reference.h): a lit shell over the same shell unlit gives, pixel by pixel, sin(T, L)
// plus the specular cone term for the strand tangent bent by gravity; fur_shading = "vertex" is
// that model at the vertices, interpolated.
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/fur_reference.h"
#include "tests/conformance/fur_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace texel::test {
namespace {

// A wall (the plane turned to face +Z) of gravity-bent fur, one shell drawn, lit by a
// directional light from above and in front; the same shell unlit gives alpha * albedo.
std::string wallScene(bool lit) {
    std::string s = R"(
[camera]
position = [0.3, 0.2, 2.0]
target = [0.0, 0.0, 0.0]
fov = 40
)";
    if (lit)
        s += R"(
[[light]]
type = "directional"
direction = [-0.2, -0.8, -0.6]
)";
    s += R"(
[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
scale = [3.0, 1.0, 3.0]
)" + furMaterial(lit ? "0.0" : "1.0", "0.4", R"(color = [0.5, 0.5, 0.5]
shininess = 6
shells = 8
fur_single_shell = 4
fur_length = 0.1
fur_density = 48
fur_gravity = 0.3
)") + blackOutput(128, 128);
    return s;
}

// fur_shading = "pixel" evaluates the model at every pixel (within 1 %); "vertex" at the
// plane's vertices, interpolated (within the tolerance printed).
void checkKajiyaKay(Context& ctx, Allocator& allocator, const std::string& shading,
                    double tolerance) {
    const std::vector<std::string> sets = {"mesh.0.material.fur_shading=" + shading};
    const Scene litScene = furScene(wallScene(true), "fur_kk_lit", sets);
    const ImageData lit = renderHdr(ctx, allocator, litScene);
    const ImageData unlit = renderHdr(ctx, allocator, furScene(wallScene(false), "fur_kk", sets));
    // The strand's world direction, dP/dh of fur.vert.glsl's model, from the scene's numbers:
    // object n = +Y and d = world down in object space, under M = Rx(90) S(3, 1, 3).
    const glm::dmat3 m =
        glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0))) *
        glm::dmat3(glm::scale(glm::dmat4(1.0), glm::dvec3(3, 1, 3)));
    const glm::dvec3 down = glm::normalize(glm::inverse(m) * glm::dvec3(0, -1, 0));
    const double g = 0.3, k = 2.0, h = 0.5;
    const glm::dvec3 t = glm::normalize(m * (glm::dvec3(0, 1, 0) + g * k * h * down));
    const glm::dvec3 l = glm::normalize(glm::dvec3(0.2, 0.8, 0.6));
    const double shellZ = 0.1 * h; // the shell's plane: object height 0.05 along world +Z
    double worst = 0;
    uint32_t compared = 0;
    for (uint32_t y = 0; y < lit.height; ++y)
        for (uint32_t x = 0; x < lit.width; ++x) {
            const double base = hdrTexel(unlit, x, y).r;
            if (base < 0.5 * 0.5) continue; // alpha >= 0.5: well inside a strand
            const Ray ray = pixelRay(litScene.camera, lit.width, lit.height, x, y);
            const double s = (shellZ - ray.origin.z) / ray.direction.z;
            const glm::dvec3 p = glm::dvec3(ray.origin) + s * glm::dvec3(ray.direction);
            const glm::dvec3 e = glm::normalize(glm::dvec3(litScene.camera.position) - p);
            // lit = alpha (albedo sinL + ks spec), unlit = alpha albedo.
            const double expected =
                kajiyaKayDiffuse(t, l) + 0.4 * kajiyaKaySpecular(t, l, e, 6.0) / 0.5;
            const double ratio = hdrTexel(lit, x, y).r / base;
            worst = std::max(worst, std::abs(ratio - expected) / expected);
            ++compared;
        }
    std::printf("[ measured ] Kajiya-Kay per %s over %u strand pixels: worst relative error "
                "%.5f (tolerance %.3f)\n",
                shading.c_str(), compared, worst, tolerance);
    EXPECT_GT(compared, 500u);
    EXPECT_LT(worst, tolerance) << shading;
}

TEST_F(Fur, KajiyaKayShadingAlongTheGravityBentStrand) {
    checkKajiyaKay(ctx(), allocator(), "pixel", 0.01);
}

// fur_shading = "vertex" is the per-pixel model (checked above) at the vertices, interpolated:
// on the 64 x 32 sphere it stays close to the per-pixel picture (shell 16 of 32 alone, lit by
// a light from the front and above: diffuse and specular both vary over it).
TEST_F(Fur, VertexShadingIsThePixelModelInterpolated) {
    const std::string text = std::string(shadowScene());
    const auto render = [&](const std::string& shading) {
        return renderHdr(
            ctx(), allocator(),
            furScene(text, "fur_vertex_shading",
                     {"mesh.1.material.fur_shading=" + shading,
                      "mesh.1.material.fur_single_shell=16", "mesh.1.material.specular=0.4",
                      "mesh.1.material.shininess=6", "light.0.shadow=false",
                      "light.0.direction=[0.3, -0.6, 0.8]", "camera.position=[0.0, 2.5, -3.0]",
                      "camera.target=[0.0, 2.0, 0.0]", "camera.up=[0.0, 1.0, 0.0]",
                      "camera.fov=30"}));
    };
    const ImageData pixel = render("pixel"), vertex = render("vertex");
    std::vector<double> errors;
    for (uint32_t y = 0; y < pixel.height; ++y)
        for (uint32_t x = 0; x < pixel.width; ++x) {
            const double p = hdrTexel(pixel, x, y).g, v = hdrTexel(vertex, x, y).g;
            if (p > 0.05) errors.push_back(std::abs(v - p) / p);
        }
    ASSERT_GT(errors.size(), 1000u);
    std::sort(errors.begin(), errors.end());
    double mean = 0;
    for (double e : errors)
        mean += e / double(errors.size());
    const double p99 = errors[errors.size() * 99 / 100];
    std::printf("[ measured ] vertex against pixel shading over %zu pixels: mean relative "
                "difference %.4f, 99th percentile %.4f, worst %.4f (tolerances 0.02, 0.10)\n",
                errors.size(), mean, p99, errors.back());
    EXPECT_LT(mean, 0.02);
    EXPECT_LT(p99, 0.10);
}

} // namespace
} // namespace texel::test
