// The fur technique (passes/fur) on lavapipe against CPU references written from its model
// (tests/conformance/fur_reference.h), not from its shaders:
//  - coverage: one shell at a time over a flat patch seen from above covers the fraction of
//    the picture that the strand statistics predict at that height, thinning toward the tips;
//  - Kajiya-Kay: a lit shell over the same shell unlit gives, pixel by pixel, sin(T, L) plus
//    the specular cone term for the strand tangent bent by gravity;
//  - shadow: the fur's ground shadow holds the base sphere's CPU-projected shadow and extends
//    beyond it by the fur, and no further, under a directional and a point light; the shells
//    read a point light's map per pixel (an occluder's projected shadow on the fur);
//  - variable length: with a length map 0 on the upper half, the upper silhouette is the bare
//    sphere's (CPU analytic) and the lower one extends by the fur's length;
//  - fins: they thicken the outline and leave the inside of it untouched, and follow the
//    strands' gravity curve;
//  - shell count: N and 2N shells converge (the difference falls as N grows); level of detail
//    keeps the picture with fewer shells and does not pop;
//  - a render is deterministic, and per-draw strand choices are pipeline variants while
//    lengths and shell counts are values.
#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "engine/render/pipeline_count.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/fur_reference.h"
#include "tests/conformance/shadowed_floor_scene.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace texel::test {
namespace {

class Fur : public GpuTest {};

Scene furScene(const std::string& text, const std::string& label,
               const std::vector<std::string>& overrides = {}) {
    return loadSceneText(text, label, testOutputDir(), overrides);
}

// A 6 x 6 patch of fur seen straight down from 2 units, unlit (ambient 1, white, no occlusion):
// a pixel's red is the shells' coverage there.
const char* kPatchFromAbove = R"(
[camera]
position = [0.0, 2.0, 0.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
fov = 45
[[mesh]]
shape = "plane"
scale = [3.0, 1.0, 3.0]
[mesh.material]
technique = "fur"
texture = "white"
ambient = 1.0
specular = 0.0
shells = 8
fur_length = 0.1
fur_density = 128
fur_ao = 0.0
fur_self_shadow = 0.0
[output]
width = 256
height = 256
background = [0.0, 0.0, 0.0]
)";

double meanRed(const ImageData& hdr) {
    double sum = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x)
            sum += hdrTexel(hdr, x, y).r;
    return sum / (double(hdr.width) * hdr.height);
}

TEST_F(Fur, EachShellCoversWhatTheStrandStatisticsPredict) {
    const FurStrandModel model; // the declared defaults: thickness 0.7, taper 0.8, variation 0.3
    const int shells = 8;
    double previous = 1.0;
    for (int k = 1; k <= shells; ++k) {
        const Scene scene = furScene(kPatchFromAbove, "fur_coverage",
                                     {"mesh.0.material.fur_single_shell=" + std::to_string(k)});
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const double measured = meanRed(hdr);
        const double h = double(k) / shells;
        const CoverageStats expected = expectedShellCoverage(model, h);
        // The strands in view: the view's width at the shell's distance, in cells (128 over 6).
        const double width = 2.0 * (2.0 - 0.1 * h) * std::tan(glm::radians(22.5));
        const double cells = std::pow(width * 128.0 / 6.0, 2.0);
        // Three standard errors of the mean over that many hashed strands, plus 0.01 for the
        // one-pixel edge ramp's discretization of ~2-pixel discs.
        const double tolerance = 3.0 * std::sqrt(expected.variance / cells) + 0.01;
        std::printf("[ measured ] shell %d (h %.3f): coverage %.4f, expected %.4f, error %+.4f "
                    "(tolerance %.4f, %.0f strands)\n",
                    k, h, measured, expected.mean, measured - expected.mean, tolerance, cells);
        EXPECT_NEAR(measured, expected.mean, tolerance) << "shell " << k;
        EXPECT_LT(measured, previous) << "shell " << k << " should be thinner than the one below";
        previous = measured;
    }
}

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
[mesh.material]
technique = "fur"
texture = "white"
color = [0.5, 0.5, 0.5]
ambient = )" +
         std::string(lit ? "0.0" : "1.0") +
         R"(
specular = 0.4
shininess = 6
shells = 8
fur_single_shell = 4
fur_length = 0.1
fur_density = 48
fur_gravity = 0.3
fur_ao = 0.0
fur_self_shadow = 0.0
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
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

// A furry sphere at height 2 over a floor, seen from straight above, under `light`: the
// 45-degree sun by default, whose shadow falls 2 units away from the sphere's image.
const char* kSun = "type = \"directional\"\ndirection = [0.0, -1.0, -1.0]\nshadow = true\n"
                   "shadow_map_size = 1024";

std::string shadowScene(const std::string& light = kSun) {
    ShadowedFloorScene scene;
    scene.camera = "position = [0.0, 6.0, -1.0]\ntarget = [0.0, 0.0, -1.0]\nup = [0.0, 0.0, "
                   "-1.0]\nfov = 50";
    scene.light = light;
    scene.floorScale = 4.0, scene.sphereHeight = 2.0, scene.sphereRadius = 0.5;
    scene.material = "technique = \"fur\"\ntexture = \"white\"\nfur_length = 0.3\n"
                     "fur_density = 48";
    scene.size = 192;
    return shadowedFloorScene(scene);
}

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
    const char* text = R"(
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
[mesh.material]
technique = "fur"
texture = "white"
ambient = 0.0
specular = 0.0
fur_length = 0.3
fur_density = 64
fur_ao = 0.0
fur_self_shadow = 0.0
[[mesh]]
shape = "sphere"
translate = [0.75, 0.25, 1.775]
scale = [0.2, 0.2, 0.2]
[mesh.material]
texture = "white"
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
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

// A sphere of radius 0.5 with fur 0.15 long (object 0.3), seen from 6 units with a narrow
// field of view, unlit: its pixels are the fur's coverage over black. No gravity, every strand
// full length (variation 0), so the outermost shell is the sphere of radius 0.65.
std::string lengthMapScene(const std::string& map) {
    return R"(
[camera]
position = [0.0, 0.0, 6.0]
target = [0.0, 0.0, 0.0]
fov = 15
[[mesh]]
shape = "sphere"
scale = [0.5, 0.5, 0.5]
[mesh.material]
technique = "fur"
texture = "white"
ambient = 1.0
specular = 0.0
shells = 32
fur_length = 0.3
fur_density = 64
fur_thickness = 0.8
fur_taper = 0.5
fur_length_variation = 0.0
fur_ao = 0.0
fur_self_shadow = 0.0
fur_length_map = ")" +
           map + R"("
[output]
width = 160
height = 160
background = [0.0, 0.0, 0.0]
)";
}

TEST_F(Fur, ALengthMapOfZeroLeavesTheBareSilhouette) {
    // v < 0.5 (the image's top half, the sphere's northern half: v = 0 is its +Y pole) bald.
    // The map repeats like every texture, so at v = 0 (the fins' roots at the pole) it blends
    // row 0 with the last row: that row is bald too (a bald spot at the south pole, which the
    // furry half's outline does not reach).
    ImageData map = ImageData::make(64, 64, 1, PixelType::U8, ColorSpace::Linear);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x)
            map.data<uint8_t>()[y * 64 + x] = y < 32 || y == 63 ? 0 : 255;
    const std::filesystem::path file = testOutputDir() / "fur_half_length.png";
    saveImage(file, map);
    const Scene scene = furScene(lengthMapScene(file.string()), "fur_length_map");
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const double radius = 0.5, outer = 0.65;
    // World size of a pixel at the sphere's distance.
    const double pixel = 2.0 * 6.0 * std::tan(glm::radians(7.5)) / hdr.height;
    double baldMax = 0, furMax = 0;
    uint32_t baseMissing = 0, baseSeen = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x) {
            const Ray ray = pixelRay(scene.camera, hdr.width, hdr.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            const double along = glm::dot(-o, d);
            const glm::dvec3 closest = o + along * d;
            const double distance = glm::length(closest); // from the sphere's centre
            // Leave out the band around the equator, where the map's edge is.
            if (std::abs(closest.y) < 0.2) continue;
            const bool covered = hdrTexel(hdr, x, y).r > 0.05;
            if (closest.y > 0) {
                if (distance < radius - pixel) ++baseSeen, baseMissing += !covered;
                if (covered) baldMax = std::max(baldMax, distance);
            } else if (covered) {
                furMax = std::max(furMax, distance);
            }
        }
    const double baldPx = (baldMax - radius) / pixel, furPx = (furMax - outer) / pixel;
    std::printf("[ measured ] bald half: silhouette %+.2f px from the bare sphere's (%u of %u "
                "inner pixels covered); furry half: %+.2f px from the fur's outer shell, which "
                "is %.1f px beyond the bare sphere (tolerance 1.5 px each)\n",
                baldPx, baseSeen - baseMissing, baseSeen, furPx, (outer - radius) / pixel);
    EXPECT_GT(baseSeen, 1000u);
    EXPECT_EQ(baseMissing, 0u);
    EXPECT_NEAR(baldPx, 0.0, 1.5);
    EXPECT_NEAR(furPx, 0.0, 1.5);
}

// Fins stand only near the silhouette: with few shells, turning them on covers more of the ring
// between the bare sphere and the fur's outer shell, and leaves every pixel well inside the outline
// (the surface turned more than ~35 degrees to the eye) as it was.
TEST_F(Fur, FinsThickenTheOutlineOnly) {
    const auto render = [&](bool fins) {
        return renderHdr(
            ctx(), allocator(),
            furScene(lengthMapScene("none"), "fur_fins",
                     {"mesh.0.material.shells=4",
                      std::string("mesh.0.material.fur_fins=") + (fins ? "true" : "false")}));
    };
    const ImageData with = render(true), without = render(false);
    const Scene scene = furScene(lengthMapScene("none"), "fur_fins");
    double ringWith = 0, ringWithout = 0;
    uint32_t ring = 0, inside = 0, insideChanged = 0;
    for (uint32_t y = 0; y < with.height; ++y)
        for (uint32_t x = 0; x < with.width; ++x) {
            const Ray ray = pixelRay(scene.camera, with.width, with.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            const double distance = glm::length(o + glm::dot(-o, d) * d);
            const size_t at = (size_t(y) * with.width + x) * with.pixelSize();
            if (distance < 0.5 * 0.8) {
                ++inside;
                insideChanged +=
                    std::memcmp(&with.bytes[at], &without.bytes[at], with.pixelSize()) != 0;
            } else if (distance > 0.5 && distance < 0.65) {
                ++ring;
                ringWith += hdrTexel(with, x, y).r, ringWithout += hdrTexel(without, x, y).r;
            }
        }
    std::printf("[ measured ] 4 shells: the outline's ring covered %.3f with fins, %.3f without; "
                "%u of %u pixels inside changed\n",
                ringWith / ring, ringWithout / ring, insideChanged, inside);
    EXPECT_EQ(insideChanged, 0u);
    EXPECT_GT(ringWith, ringWithout * 1.1);
}

// Fins follow the strands' gravity curve: a thin wall facing +Z (2 units tall, fur 0.3 long,
// gravity 1, exponent 2) seen exactly from the side (+X), far away and with a narrow view, so
// its fins (their edges run up the wall, facing the eye) are seen face-on and the shells
// edge-on. Strands as thick as their cells and all full length: a fin is an opaque ribbon, its
// top edge the curve of the root at the wall's top, y = 1 - L g (z / L)^2 at depth z = L h
// (strand_curve.inc's P(h)), in fin.geom.glsl's 4 straight pieces. A straight fin's top (root
// to tip) would be 1 - L g (z / L).
TEST_F(Fur, FinsFollowTheGravityCurve) {
    const char* wall = R"(
[camera]
position = [20.0, 0.85, 0.15]
target = [0.0, 0.85, 0.15]
fov = 1.3
[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
scale = [0.02, 1.0, 1.0]
[mesh.material]
technique = "fur"
texture = "white"
ambient = 1.0
specular = 0.0
shells = 2
fur_length = 0.3
fur_density = 64
fur_thickness = 1.0
fur_taper = 0.0
fur_length_variation = 0.0
fur_gravity = 1.0
fur_gravity_exponent = 2.0
fur_fin_opacity = 1.0
fur_ao = 0.0
fur_self_shadow = 0.0
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
    const Scene scene = furScene(wall, "fur_fin_curve");
    const ImageData with = renderHdr(ctx(), allocator(), scene);
    const ImageData without = renderHdr(
        ctx(), allocator(), furScene(wall, "fur_fin_curve", {"mesh.0.material.fur_fins=false"}));
    const double length = 0.3, gravity = 1.0;
    const double pixel = 2.0 * 20.0 * std::tan(glm::radians(0.65)) / with.height; // world units
    double worst = 0, curve = 0, chord = 0;
    uint32_t columns = 0;
    for (uint32_t x = 0; x < with.width; ++x) {
        // The top of the fins in this column: the first pixel from the top they cover.
        for (uint32_t y = 0; y < with.height; ++y) {
            if (hdrTexel(with, x, y).r - hdrTexel(without, x, y).r < 0.25) continue;
            const Ray ray = pixelRay(scene.camera, with.width, with.height, x, y);
            const glm::dvec3 o(ray.origin), d(ray.direction);
            const glm::dvec3 p = o + (-o.x / d.x) * d; // on the wall's plane x = 0
            const double h = p.z / length;
            if (h > 0.1 && h < 0.9) {
                // fin.geom.glsl's 4 straight pieces of the curve: h^2 between the pieces' ends.
                const double j = std::floor(h * 4.0), h0 = j / 4.0, h1 = (j + 1.0) / 4.0;
                const double pieces = h0 * h0 + (h - h0) / (h1 - h0) * (h1 * h1 - h0 * h0);
                worst = std::max(worst, std::abs(p.y - (1.0 - length * gravity * pieces)) / pixel);
                curve = std::max(curve, std::abs(p.y - (1.0 - length * gravity * h * h)) / pixel);
                chord = std::max(chord, length * gravity * (h - h * h) / pixel);
                ++columns;
            }
            break;
        }
    }
    std::printf("[ measured ] fins' top edge over %u columns: worst %.2f px from the curve's 4 "
                "straight pieces (tolerance 1.5 px), %.2f px from the smooth curve (the pieces "
                "stray 1/64 L g = %.2f px); a straight fin's would be up to %.1f px off\n",
                columns, worst, curve, length * gravity / 64.0 / pixel, chord);
    EXPECT_GT(columns, 60u);
    EXPECT_LT(worst, 1.5);
    EXPECT_GT(chord, 10.0);
}

double meanAbsDifference(const ImageData& a, const ImageData& b) {
    double sum = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
            sum += std::abs(hdrTexel(a, x, y).r - hdrTexel(b, x, y).r);
    return sum / (double(a.width) * a.height);
}

// Level of detail: at 6 units with fur_lod_distance 2, the 32 shells become 10.7, each more
// opaque: the picture stays close to all 32 shells'; and where N' crosses 11 (the camera moving
// 0.4 % of its distance) the picture changes no more than the move changes it without LOD.
TEST_F(Fur, LevelOfDetailThinsShellsWithoutPopping) {
    const auto render = [&](double distance, bool lod) {
        char camera[64];
        std::snprintf(camera, sizeof camera, "camera.position=[0.0, 0.0, %.6f]", distance);
        return renderHdr(
            ctx(), allocator(),
            furScene(lengthMapScene("none"), "fur_lod",
                     {camera, "mesh.0.material.fur_length_variation=0.3",
                      std::string("mesh.0.material.fur_lod_distance=") + (lod ? "2" : "0")}));
    };
    const ImageData full = render(6.0, false), lod = render(6.0, true);
    const double covered = meanRed(full);
    const double thinned = meanAbsDifference(full, lod);
    const double d1 = 64.0 / 11.02, d2 = 64.0 / 10.98; // N' = 11.02 and 10.98
    const double popLod = meanAbsDifference(render(d1, true), render(d2, true));
    const double popFull = meanAbsDifference(render(d1, false), render(d2, false));
    std::printf("[ measured ] 10.7 of 32 shells at 6 units: mean |difference| %.5f (the mean "
                "coverage is %.4f); across N' = 11: %.5f with LOD, %.5f without (the move "
                "alone)\n",
                thinned, covered, popLod, popFull);
    EXPECT_LT(thinned, 0.1 * covered);
    EXPECT_LT(popLod, 2.0 * popFull + 1e-4);
}

TEST_F(Fur, MoreShellsConverge) {
    std::vector<ImageData> frames;
    const std::vector<int> counts = {8, 16, 32, 64};
    for (int n : counts)
        frames.push_back(renderHdr(ctx(), allocator(),
                                   furScene(lengthMapScene("none"), "fur_shells",
                                            {"mesh.0.material.shells=" + std::to_string(n),
                                             "mesh.0.material.fur_length_variation=0.3",
                                             "output.width=128", "output.height=128"})));
    double previous = 1e30;
    for (size_t k = 0; k + 1 < frames.size(); ++k) {
        double sum = 0;
        const ImageData &a = frames[k], &b = frames[k + 1];
        for (uint32_t y = 0; y < a.height; ++y)
            for (uint32_t x = 0; x < a.width; ++x)
                sum += std::abs(hdrTexel(a, x, y).r - hdrTexel(b, x, y).r);
        const double mean = sum / (double(a.width) * a.height);
        std::printf("[ measured ] shells %d vs %d: mean |difference| %.5f\n", counts[k],
                    counts[k + 1], mean);
        EXPECT_LT(mean, previous) << counts[k] << " vs " << counts[k + 1];
        previous = mean;
    }
}

TEST_F(Fur, RendersAreDeterministic) {
    const Scene scene = furScene(shadowScene(), "fur_determinism");
    const ImageData a = renderHdr(ctx(), allocator(), scene);
    const ImageData b = renderHdr(ctx(), allocator(), scene);
    EXPECT_EQ(a.bytes, b.bytes);
}

// The strand function's numbers are specialization constants (a pipeline per combination, no
// run-time branch on them); fur_length, fur_gravity and shells are push constants and the
// instance count. Each change's frame equals a fresh renderer's.
TEST_F(Fur, StrandChoicesArePipelineVariantsAndLengthsAreValues) {
    const auto changed = [&](const std::string& change, uint64_t& created) {
        FrameRenderer live(ctx(), allocator(), furScene(shadowScene(), "fur_live"));
        live.render();
        created = live.apply({change}).pipelinesCreated;
        RenderRequest request;
        request.readHdr = true;
        const ImageData after = live.render(request).hdr;
        const ImageData fresh =
            renderHdr(ctx(), allocator(), furScene(shadowScene(), "fur_live", {change}));
        EXPECT_EQ(after.bytes, fresh.bytes) << change;
        std::printf("[ measured ] %s: %llu pipelines created\n", change.c_str(),
                    (unsigned long long)created);
    };
    uint64_t created = 0;
    for (const char* c : {"mesh.1.material.fur_taper=0.3", "mesh.1.material.fur_density=20",
                          "mesh.1.material.fur_ao=0.1"}) {
        changed(c, created);
        EXPECT_GE(created, 1u) << c;
    }
    for (const char* c : {"mesh.1.material.fur_length=0.2", "mesh.1.material.shells=12",
                          "mesh.1.material.fur_gravity=1"}) {
        changed(c, created);
        EXPECT_EQ(created, 0u) << c;
    }
}

TEST_F(Fur, BadParametersAreOneLineInputErrors) {
    for (const char* bad :
         {"mesh.1.material.shells=0", "mesh.1.material.shells=257",
          "mesh.1.material.fur_length=-0.1", "mesh.1.material.fur_single_shell=40"}) {
        try {
            Scene scene = furScene(shadowScene(), "fur_bad", {bad});
            checkTechniques(scene);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            std::printf("[ message ] %s -> %s\n", bad, e.what());
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
    }
}

} // namespace
} // namespace texel::test
