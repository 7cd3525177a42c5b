// A displaced sphere's silhouette and its shadow (technique = "displacement", its own
// depth-only variant in the shadow pass) match a CPU ray march of r = 1 + F(u, v)
// (displacement_reference.h) and differ from the undisplaced sphere's.
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/displacement_reference.h"
#include "tests/conformance/displacement_scenes.h"
#include "tests/conformance/silhouette_shadow_scene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace texel::test {
namespace {

// Whether some pixel within `radius` of (x, y) has the other value in `m`.
bool nearEdge(const std::vector<bool>& m, uint32_t size, int x, int y, int radius) {
    const bool v = m[size_t(y) * size + x];
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int u = x + dx, w = y + dy;
            if (u < 0 || w < 0 || u >= int(size) || w >= int(size)) continue;
            if (m[size_t(w) * size + u] != v) return true;
        }
    return false;
}

struct MaskComparison {
    uint64_t pixels = 0, edge = 0, mismatched = 0;
};

// GPU mask against a CPU one, pixels within `radius` of the CPU mask's edge not compared.
MaskComparison compareMasks(const std::vector<bool>& gpu, const std::vector<bool>& cpu,
                            uint32_t size, int radius,
                            const std::vector<bool>* consider = nullptr) {
    MaskComparison c;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            if (consider && !(*consider)[i]) continue;
            ++c.pixels;
            if (nearEdge(cpu, size, int(x), int(y), radius)) {
                ++c.edge;
                continue;
            }
            c.mismatched += gpu[i] != cpu[i];
        }
    return c;
}

// The displaced sphere r = 1 + F(u, v) changes the outline: the GPU's matches a CPU ray march
// of that surface (camera_rays.h, no projection matrix) except within a pixel of its edge, and
// differs from the undisplaced sphere's.
TEST_F(Displacement, SilhouetteMatchesRayMarchOfTheDisplacedSphere) {
    constexpr uint32_t kSize = 160;
    const Camera camera{{0.0f, 0.4f, 3.6f}, {0, 0, 0}, {0, 1, 0}, 40.0f};
    displace::DisplacedSphere sphere;
    sphere.field = {"sine", {6, 3}, 0.24, -0.5};
    const std::vector<bool> plain = [&] {
        std::vector<bool> m(kSize * kSize);
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const Ray r = pixelRay(camera, kSize, kSize, x, y);
                const glm::dvec3 o(r.origin), d(r.direction);
                const double b = glm::dot(o, d), q = glm::dot(o, o) - 1.0;
                m[y * kSize + x] = b * b - q >= 0 && -b > 0;
            }
        return m;
    }();
    std::vector<bool> displaced(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(camera, kSize, kSize, x, y);
            displaced[y * kSize + x] =
                sphere.hit(glm::dvec3(r.origin), glm::dvec3(r.direction)).has_value();
        }
    for (const char* path : {"tessellation", "vertex"}) {
        const std::string text = sceneText(
            cameraText(camera.position, camera.target, camera.fov),
            meshText("sphere", std::string("height = \"sine\"\nuv_scale = [6.0, 3.0]\n"
                                           "height_scale = 0.24\nheight_bias = -0.5\n"
                                           "displacement_view = \"facing\"\n"
                                           "displacement_path = \"") +
                                   path + "\"\n" +
                                   (std::string(path) == "tessellation" ? "tess_edge_pixels = 4.0\n"
                                                                        : "vertex_grid = 256\n")),
            kSize);
        const std::vector<bool> gpu = coverage(render(text, "displacement_silhouette").hdr);
        const MaskComparison withDisplacement = compareMasks(gpu, displaced, kSize, 1);
        const MaskComparison withoutDisplacement = compareMasks(gpu, plain, kSize, 1);
        uint64_t outlineChange = 0;
        for (size_t i = 0; i < displaced.size(); ++i)
            outlineChange += displaced[i] != plain[i];
        std::printf("[ measured ] silhouette, %s: %llu pixels differ from the ray-marched "
                    "displaced sphere beyond 1 px of its edge (%llu edge pixels), %llu from the "
                    "undisplaced sphere (the CPU outlines differ in %llu pixels)\n",
                    path, (unsigned long long)withDisplacement.mismatched,
                    (unsigned long long)withDisplacement.edge,
                    (unsigned long long)withoutDisplacement.mismatched,
                    (unsigned long long)outlineChange);
        EXPECT_LE(withDisplacement.mismatched, 3u) << path;
        EXPECT_GT(withoutDisplacement.mismatched, 300u) << path;
    }
}

// Shadows come from the displaced surface (the technique's own depth-only variant in the
// shadow pass): a displaced sphere's shadow on a plane matches the CPU's rays toward the light
// against the ray-marched surface except within 2 px of the shadow's edge, and not the round
// shadow of the undisplaced sphere.
TEST_F(Displacement, ShadowMatchesRayMarchOfTheDisplacedSphere) {
    constexpr uint32_t kSize = 192;
    const glm::dvec3 centre = kShadowSphereCentre, toLight = kShadowToLight;
    displace::DisplacedSphere sphere;
    sphere.centre = centre;
    sphere.field = {"sine", {4, 2}, 0.4, -0.5};
    std::vector<bool> onPlane(kSize * kSize, false), shadowed(kSize * kSize, false),
        roundShadow(kSize * kSize, false);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(kShadowCamera, kSize, kSize, x, y);
            const glm::dvec3 o(r.origin), d(r.direction);
            const double tPlane = -o.y / d.y;
            if (tPlane <= 0) continue;
            const glm::dvec3 p = o + tPlane * d;
            if (std::abs(p.x) > 3.0 || std::abs(p.z) > 3.0) continue;
            const std::optional<double> tSphere = sphere.hit(o, d, 2e-3);
            if (tSphere && *tSphere < tPlane) continue; // the sphere itself
            const size_t i = y * kSize + x;
            onPlane[i] = true;
            shadowed[i] = sphere.hit(p, toLight, 2e-3).has_value();
            const glm::dvec3 q = p - centre;
            const double b = glm::dot(q, toLight), c = glm::dot(q, q) - 1.0;
            roundShadow[i] = b * b - c >= 0 && -b > 0;
        }
    const std::string text =
        kShadowCameraSunAndFloor +
        meshText("sphere",
                 "height = \"sine\"\nuv_scale = [4.0, 2.0]\nheight_scale = 0.4\n"
                 "height_bias = -0.5\nambient = 0.0\nspecular = 0.0\n",
                 "translate = [0.0, 1.4, 0.0]\n") +
        "[output]\nwidth = 192\nheight = 192\nbackground = [0.0, 0.0, 0.0]\n";
    const ImageData hdr = render(text, "displacement_shadow").hdr;
    const float lit = float(toLight.y); // N.L on the plane, white, intensity 1
    std::vector<bool> gpu(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x)
            gpu[y * kSize + x] = hdrAt(hdr, x, y).r < 0.5f * lit;
    const MaskComparison displaced = compareMasks(gpu, shadowed, kSize, 2, &onPlane);
    const MaskComparison round = compareMasks(gpu, roundShadow, kSize, 2, &onPlane);
    uint64_t shadowPixels = 0, differ = 0;
    for (size_t i = 0; i < onPlane.size(); ++i)
        if (onPlane[i]) shadowPixels += shadowed[i], differ += shadowed[i] != roundShadow[i];
    std::printf("[ measured ] shadow: %llu plane pixels, %llu in the displaced sphere's shadow "
                "(CPU), %llu mismatched beyond 2 px of its edge (%llu edge pixels); against the "
                "undisplaced sphere's shadow %llu mismatched (the CPU shadows differ in %llu)\n",
                (unsigned long long)displaced.pixels, (unsigned long long)shadowPixels,
                (unsigned long long)displaced.mismatched, (unsigned long long)displaced.edge,
                (unsigned long long)round.mismatched, (unsigned long long)differ);
    EXPECT_GT(shadowPixels, 500u);
    EXPECT_LE(displaced.mismatched, 5u);
    EXPECT_GT(round.mismatched, 300u);
}

} // namespace
} // namespace texel::test
