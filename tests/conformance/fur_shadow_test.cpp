// The fur's shadows (passes/fur) on lavapipe against CPU projections: the fur's ground shadow
// holds the base sphere's CPU-projected shadow and extends beyond it by the fur, and no further,
// under a directional and a point light; the shells read a point light's map per pixel (an
// occluder's projected shadow on the fur).
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/fur_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace texel::test {
namespace {

// Whether the ray from p toward the light (l, unit) passes within `radius` of `centre`.
bool shadowedBySphere(glm::dvec3 p, glm::dvec3 l, glm::dvec3 centre, double radius) {
    const glm::dvec3 c = centre - p;
    const double along = glm::dot(c, l);
    return along > 0 && glm::dot(c, c) - along * along < radius * radius;
}

// The light of a shadow test: the sun (direction toward it) or a point light (its position and
// intensity), as the scene's [[light]] table.
struct TestLight {
    std::string toml;
    bool point = false;
    glm::dvec3 v; // toward the sun, unit; or the point light's position
    double intensity = 1.0;
    // Toward the light from p, unit, and the light a white floor at p gets without shadow.
    glm::dvec3 toLight(glm::dvec3 p) const { return point ? glm::normalize(v - p) : v; }
    double litFloor(glm::dvec3 p) const {
        const glm::dvec3 l = toLight(p);
        const double d2 = point ? glm::dot(v - p, v - p) : 1.0;
        return intensity * l.y / d2;
    }
};

const TestLight& sun() {
    static const TestLight l{kSun, false, glm::normalize(glm::dvec3(0, 1, 1))};
    return l;
}

// A point light above and behind the sphere: the same shadow's place as the sun's (the line
// from the light through the centre meets the floor at z = -2), twice its size.
const TestLight& pointLight() {
    static const TestLight l{"type = \"point\"\nposition = [0.0, 4.0, 2.0]\nintensity = 20.0\n"
                             "shadow = true\nshadow_map_size = 512",
                             true, glm::dvec3(0, 4, 2), 20.0};
    return l;
}

// The fraction of the fur's ring that is dark; fails the test if the base sphere's shadow is
// not wholly dark or anything beyond the fur is.
double shadowRing(Context& ctx, Allocator& allocator, int shadowShells, const TestLight& light) {
    const Scene scene =
        furScene(shadowScene(light.toml), "fur_shadow",
                 {"mesh.1.material.fur_shadow_shells=" + std::to_string(shadowShells)});
    const ImageData hdr = renderHdr(ctx, allocator, scene);
    const glm::dvec3 centre(0, 2, 0);
    const double radius = 0.5, fur = 0.5 * 0.3, margin = 0.03; // world units
    uint32_t baseInside = 0, baseDark = 0, ring = 0, ringDark = 0, beyondDark = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x) {
            const Ray ray = pixelRay(scene.camera, hdr.width, hdr.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            // Pixels that see the sphere and its fur are not floor.
            const glm::dvec3 oc = centre - o;
            const double along = glm::dot(oc, d);
            if (glm::dot(oc, oc) - along * along < std::pow(radius + fur + margin, 2)) continue;
            const glm::dvec3 p = o + (-o.y / d.y) * d;
            if (std::abs(p.x) > 3.9 || std::abs(p.z) > 3.9) continue;
            const glm::dvec3 l = light.toLight(p);
            const bool dark = hdrTexel(hdr, x, y).g < 0.5 * light.litFloor(p);
            if (shadowedBySphere(p, l, centre, radius - margin)) {
                ++baseInside, baseDark += dark;
            } else if (shadowedBySphere(p, l, centre, radius + fur - margin) &&
                       !shadowedBySphere(p, l, centre, radius + margin)) {
                ++ring, ringDark += dark;
            } else if (!shadowedBySphere(p, l, centre, radius + fur + margin)) {
                beyondDark += dark;
            }
        }
    const double dark = double(ringDark) / std::max(ring, 1u);
    std::printf("[ measured ] %s light, %d shells cast: base sphere's shadow %u of %u pixels "
                "dark; the fur's ring %u of %u dark (%.2f); dark beyond the fur: %u\n",
                light.point ? "point" : "directional", shadowShells, baseDark, baseInside, ringDark,
                ring, dark, beyondDark);
    EXPECT_GT(baseInside, 200u);
    EXPECT_EQ(baseDark, baseInside);
    EXPECT_EQ(beyondDark, 0u);
    return dark;
}

TEST_F(Fur, GroundShadowHoldsTheBaseSphereAndTheFur) {
    // The default 8 of 32 shells in the shadow map, and all 32: denser, a darker ring.
    const double some = shadowRing(ctx(), allocator(), 8, sun());
    const double all = shadowRing(ctx(), allocator(), 32, sun());
    EXPECT_GT(some, 0.2) << "the fur should darken a fifth of its ring at least";
    EXPECT_GT(all, some);
}

// A point light's six-face map: the fur casts into the faces it covers and the floor reads the
// face of each point's direction (the shells choose theirs per pixel, fur_lighting.inc).
TEST_F(Fur, PointLightGroundShadowHoldsTheBaseSphereAndTheFur) {
    const double dark = shadowRing(ctx(), allocator(), 8, pointLight());
    EXPECT_GT(dark, 0.2) << "the fur should darken a fifth of its ring at least";
}

// The shells read a point light's map per pixel (its cube face by the direction from the light,
// fur_lighting.inc): a small opaque sphere between a point light and the fur darkens the fur in
// its CPU-projected shadow and leaves the rest lit. Pixels are classed by where their ray meets
// the base sphere and the fur's outer shell, both in the occluder's shadow or both out of it.
TEST_F(Fur, PointLightShadowsTheShellsPerPixel) {
    const glm::dvec3 light(1.5, 0.5, 3.0), occluder(0.75, 0.25, 1.775);
    const double occluderRadius = 0.2, radius = 0.5, outer = 0.65;
    const std::string text = R"(
[camera]
position = [0.0, 0.0, 6.0]
target = [0.0, 0.0, 0.0]
fov = 20
[[light]]
type = "point"
position = [1.5, 0.5, 3.0]
intensity = 10.0
shadow = true
shadow_map_size = 512
[[mesh]]
shape = "sphere"
scale = [0.5, 0.5, 0.5]
)" + furMaterial("0.0", "0.0", "fur_length = 0.3\nfur_density = 64\n") +
                             R"([[mesh]]
shape = "sphere"
translate = [0.75, 0.25, 1.775]
scale = [0.2, 0.2, 0.2]
[mesh.material]
texture = "white"
)" + blackOutput(128, 128);
    const Scene scene = furScene(text, "fur_point_shadow");
    const ImageData shadowed = renderHdr(ctx(), allocator(), scene);
    const ImageData lit =
        renderHdr(ctx(), allocator(), furScene(text, "fur_point_shadow", {"light.0.shadow=false"}));
    // Where the ray first meets the sphere of radius r about the origin (or no hit).
    const auto hit = [](glm::dvec3 o, glm::dvec3 d, double r, glm::dvec3& p) {
        const double b = glm::dot(o, d), c = glm::dot(o, o) - r * r, disc = b * b - c;
        if (disc < 0) return false;
        p = o + (-b - std::sqrt(disc)) * d;
        return true;
    };
    const auto inShadow = [&](glm::dvec3 p) {
        return shadowedBySphere(p, glm::normalize(light - p), occluder, occluderRadius);
    };
    double inside = 0, outside = 0;
    uint32_t nInside = 0, nOutside = 0;
    for (uint32_t y = 0; y < lit.height; ++y)
        for (uint32_t x = 0; x < lit.width; ++x) {
            const Ray ray = pixelRay(scene.camera, lit.width, lit.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            glm::dvec3 base, top, q;
            if (!hit(o, d, radius, base) || !hit(o, d, outer, top)) continue;
            if (hit(o - occluder, d, occluderRadius + 0.02, q)) continue; // sees the occluder
            const double l = hdrTexel(lit, x, y).g;
            if (l < 0.05) continue; // unlit side or a gap between strands
            const double ratio = hdrTexel(shadowed, x, y).g / l;
            const bool a = inShadow(base), b = inShadow(top);
            if (a && b) inside += ratio, ++nInside;
            if (!a && !b) outside += ratio, ++nOutside;
        }
    inside /= std::max(nInside, 1u), outside /= std::max(nOutside, 1u);
    std::printf("[ measured ] point light through the fur: shadowed / unshadowed %.3f over %u "
                "pixels in the occluder's shadow, %.3f over %u outside it\n",
                inside, nInside, outside, nOutside);
    EXPECT_GT(nInside, 100u);
    EXPECT_GT(nOutside, 100u);
    EXPECT_LT(inside, 0.2);
    EXPECT_GT(outside, 0.7);
}

} // namespace
} // namespace texel::test
