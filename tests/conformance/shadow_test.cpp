// Shadow maps against an independent CPU reference: the CPU casts each plane pixel's camera ray
// (camera_rays.h, no projection matrix) to the plane, then a ray from that point toward the
// light against the analytic occluder (sphere or box); the GPU's shadowed-pixel mask must match
// except within 2 pixels of the shadow's edge. Measured and asserted at the default bias:
//  - acne: lit plane pixels (and the sphere's lit side) that the GPU darkens;
//  - peter-panning: at the contact of a box resting on the plane, plane pixels in the box's
//    shadow that the GPU leaves lit.
// Materials are white, ambient 0 and specular 0, so a lit plane pixel is N.L and a shadowed
// one is black; the mask threshold is half the lit value.
#include "engine/io/color.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace texel::test {
namespace {

class Shadows : public GpuTest {};

constexpr uint32_t kSize = 192;
constexpr float kPlaneHalf = 3.0f; // the plane's scale: x, z in [-3, 3]
const glm::vec3 kLightDir = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));

std::string sceneText(const std::string& occluder) {
    return R"(
[camera]
position = [0.0, 6.0, 4.5]
target = [0.0, 0.0, 0.0]
fov = 40
[[light]]
type = "directional"
direction = [-0.4, -1.0, -0.3]
shadow = true
[[mesh]]
shape = "plane"
scale = [3.0, 1.0, 3.0]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
)" + occluder + R"(
[output]
width = 192
height = 192
background = [0.0, 0.0, 0.0]
)";
}

// Ray parameter of the first hit with a sphere, if any (t > 1e-4).
std::optional<float> hitSphere(const Ray& r, glm::vec3 c, float radius) {
    const glm::vec3 o = r.origin - c;
    const float b = glm::dot(o, r.direction), q = glm::dot(o, o) - radius * radius;
    const float disc = b * b - q;
    if (disc < 0) return std::nullopt;
    const float t = -b - std::sqrt(disc);
    if (t > 1e-4f) return t;
    const float t2 = -b + std::sqrt(disc);
    return t2 > 1e-4f ? std::optional<float>(t2) : std::nullopt;
}

// Slab test against an axis-aligned box.
std::optional<float> hitBox(const Ray& r, glm::vec3 lo, glm::vec3 hi) {
    float t0 = 1e-4f, t1 = 1e30f;
    for (int a = 0; a < 3; ++a) {
        const float inv = 1.0f / r.direction[a];
        float tn = (lo[a] - r.origin[a]) * inv, tf = (hi[a] - r.origin[a]) * inv;
        if (tn > tf) std::swap(tn, tf);
        t0 = std::max(t0, tn);
        t1 = std::min(t1, tf);
        if (t0 > t1) return std::nullopt;
    }
    return t0;
}

using Occluder = std::function<std::optional<float>(const Ray&)>;

// A cube of side 1 standing on the plane, axis-aligned: the mesh and its analytic occluder.
constexpr const char* kBox = R"(
[[mesh]]
shape = "cube"
translate = [0.0, 0.5, 0.0]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
)";
std::optional<float> hitUnitBox(const Ray& r) {
    return hitBox(r, glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 1.0f, 0.5f));
}

struct Mask {
    // Per pixel: -1 not a visible plane pixel, 0 lit, 1 shadowed.
    std::vector<int> plane;
    std::vector<bool> occluder; // the occluder itself covers the pixel
};

Mask cpuMask(const Camera& camera, const Occluder& occluder, glm::vec3 lightDir = kLightDir) {
    Mask m{std::vector<int>(kSize * kSize, -1), std::vector<bool>(kSize * kSize, false)};
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(camera, kSize, kSize, x, y);
            const float tPlane = -ray.origin.y / ray.direction.y;
            const std::optional<float> tOcc = occluder(ray);
            if (tOcc && (tPlane <= 0 || *tOcc < tPlane)) {
                m.occluder[y * kSize + x] = true;
                continue;
            }
            if (tPlane <= 0) continue;
            const glm::vec3 p = ray.origin + tPlane * ray.direction;
            if (std::abs(p.x) > kPlaneHalf || std::abs(p.z) > kPlaneHalf) continue;
            m.plane[y * kSize + x] = occluder(Ray{p, -lightDir}) ? 1 : 0;
        }
    return m;
}

// Whether a visible plane pixel within `radius` of (x, y) has the other CPU mask value.
bool nearEdge(const Mask& m, int x, int y, int radius) {
    const int v = m.plane[y * kSize + x];
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int u = x + dx, w = y + dy;
            if (u < 0 || w < 0 || u >= int(kSize) || w >= int(kSize)) continue;
            const int o = m.plane[w * kSize + u];
            if (o >= 0 && o != v) return true;
        }
    return false;
}

bool nearOccluder(const Mask& m, int x, int y, int radius) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int u = x + dx, w = y + dy;
            if (u >= 0 && w >= 0 && u < int(kSize) && w < int(kSize) && m.occluder[w * kSize + u])
                return true;
        }
    return false;
}

struct Comparison {
    uint64_t planePixels = 0, shadowed = 0, edge = 0, mismatched = 0, acne = 0, gap = 0;
};

// The GPU's linear radiance (red channel of the HDR image) against the CPU mask.
Comparison compare(const ImageData& hdr, const Mask& m) {
    const float lit = -kLightDir.y; // N.L of the plane, white albedo, intensity 1
    Comparison c;
    for (int y = 0; y < int(kSize); ++y)
        for (int x = 0; x < int(kSize); ++x) {
            const int want = m.plane[y * kSize + x];
            if (want < 0) continue;
            ++c.planePixels;
            c.shadowed += want;
            if (nearEdge(m, x, y, 2)) {
                ++c.edge;
                continue;
            }
            const float r = halfToFloat(hdr.data<uint16_t>()[(y * kSize + x) * 4]);
            const int got = r < 0.5f * lit ? 1 : 0;
            if (got != want) {
                ++c.mismatched;
                if (want == 1 && nearOccluder(m, x, y, 2)) ++c.gap;
            }
            // Acne: a lit pixel darkened at all (1 % for the 16-bit float store).
            if (want == 0 && r < 0.99f * lit) ++c.acne;
        }
    return c;
}

void print(const char* what, const Comparison& c) {
    std::printf("[ measured ] %s: %llu plane pixels, %llu shadowed (CPU), %llu within 2 px of "
                "the edge (not compared), %llu mismatched elsewhere, acne %llu, contact gap "
                "%llu\n",
                what, (unsigned long long)c.planePixels, (unsigned long long)c.shadowed,
                (unsigned long long)c.edge, (unsigned long long)c.mismatched,
                (unsigned long long)c.acne, (unsigned long long)c.gap);
}

TEST_F(Shadows, SphereAbovePlaneMatchesRayCast) {
    const glm::vec3 center(0.3f, 1.0f, 0.2f);
    const float radius = 0.6f;
    const Scene scene = loadSceneText(sceneText(R"(
[[mesh]]
shape = "sphere"
translate = [0.3, 1.0, 0.2]
scale = [0.6, 0.6, 0.6]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
)"),
                                      "shadow_sphere", testOutputDir());
    const Mask mask = cpuMask(scene.camera, [&](const Ray& r) {
        return hitSphere(r, center, radius);
    });
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const Comparison c = compare(hdr, mask);
    print("sphere above plane", c);
    EXPECT_GT(c.shadowed, 500u); // the shadow is in view and sizeable
    EXPECT_EQ(c.mismatched, 0u);
    EXPECT_EQ(c.acne, 0u);

    // The sphere's own lit side: away from the terminator (N.L > 0.3) it is fully lit, so its
    // radiance is N.L of the analytic normal within the mesh's faceting (5 %).
    uint64_t sphereLit = 0, sphereAcne = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
            const std::optional<float> t = hitSphere(ray, center, radius);
            if (!t) continue;
            const glm::vec3 n = glm::normalize(ray.origin + *t * ray.direction - center);
            const float nl = glm::dot(n, -kLightDir);
            if (nl < 0.3f) continue;
            // Skip the silhouette's pixels: their centres may fall on the plane.
            bool inner = true;
            for (int d = -1; d <= 1; d += 2)
                inner = inner && hitSphere(pixelRay(scene.camera, kSize, kSize, x + d, y), center,
                                           radius) &&
                        hitSphere(pixelRay(scene.camera, kSize, kSize, x, y + d), center, radius);
            if (!inner) continue;
            ++sphereLit;
            const float r = halfToFloat(hdr.data<uint16_t>()[(y * kSize + x) * 4]);
            if (r < 0.95f * nl) ++sphereAcne;
        }
    std::printf("[ measured ] sphere lit side: %llu pixels, %llu darker than 0.95 N.L (acne)\n",
                (unsigned long long)sphereLit, (unsigned long long)sphereAcne);
    EXPECT_GT(sphereLit, 300u);
    EXPECT_EQ(sphereAcne, 0u);
}

// Two shadowed lights: each renders its own layer of the shadow-map array, and each plane pixel
// receives the sum of the lights that reach it.
TEST_F(Shadows, TwoLightsEachCastTheirOwnShadow) {
    const glm::vec3 second = glm::normalize(glm::vec3(0.6f, -1.0f, 0.2f));
    std::string text = sceneText(kBox);
    text.replace(text.find("[[mesh]]"), 8, R"([[light]]
type = "directional"
direction = [0.6, -1.0, 0.2]
intensity = 0.5
shadow = true
[[mesh]])");
    const Scene scene = loadSceneText(text, "shadow_two_lights", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    RenderRequest request;
    request.readHdr = true;
    const RenderResult result = renderer.render(request);
    EXPECT_NE(result.graphDump.find("'shadow map light 1'"), std::string::npos);
    EXPECT_NE(result.graphDump.find("DepthAttachment mips 0 layers 1 (clear)"), std::string::npos)
        << "the second light renders layer 1";
    const Mask first = cpuMask(scene.camera, hitUnitBox, kLightDir);
    const Mask other = cpuMask(scene.camera, hitUnitBox, second);
    uint64_t compared = 0, wrong = 0, inBoth = 0;
    for (int y = 0; y < int(kSize); ++y)
        for (int x = 0; x < int(kSize); ++x) {
            const int a = first.plane[y * kSize + x], b = other.plane[y * kSize + x];
            if (a < 0 || nearEdge(first, x, y, 2) || nearEdge(other, x, y, 2)) continue;
            const float want = (a ? 0.0f : -kLightDir.y) + (b ? 0.0f : -0.5f * second.y);
            const float got = halfToFloat(result.hdr.data<uint16_t>()[(y * kSize + x) * 4]);
            ++compared;
            inBoth += a && b;
            wrong += std::abs(got - want) > 0.01f;
        }
    std::printf("[ measured ] two shadowed lights: %llu plane pixels compared, %llu off by more "
                "than 0.01 (%llu in both shadows)\n",
                (unsigned long long)compared, (unsigned long long)wrong,
                (unsigned long long)inBoth);
    EXPECT_GT(compared, 20000u);
    EXPECT_EQ(wrong, 0u);
}

// A point light: six cube-face layers; the plane's lit radiance is N.L / d^2 at each point, and
// the CPU ray toward the light position decides the shadow.
TEST_F(Shadows, PointLightMatchesRayCast) {
    const glm::vec3 light(0.8f, 3.0f, 0.6f), center(0.3f, 1.0f, 0.2f);
    const float intensity = 9.0f, radius = 0.6f;
    std::string text = sceneText(R"(
[[mesh]]
shape = "sphere"
translate = [0.3, 1.0, 0.2]
scale = [0.6, 0.6, 0.6]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
)");
    // The directional light's type and direction (a point light reads no direction).
    const std::string directional = "type = \"directional\"\ndirection = [-0.4, -1.0, -0.3]";
    text.replace(text.find(directional), directional.size(),
                 "type = \"point\"\nposition = [0.8, 3.0, 0.6]\nintensity = 9.0");
    const Scene scene = loadSceneText(text, "shadow_point", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    RenderRequest request;
    request.readHdr = true;
    const RenderResult result = renderer.render(request);
    EXPECT_NE(result.graphDump.find("'shadow map light 0 face -Y'"), std::string::npos);

    // The CPU mask, and the expected lit radiance, per plane pixel.
    Mask mask{std::vector<int>(kSize * kSize, -1), std::vector<bool>(kSize * kSize, false)};
    std::vector<float> lit(kSize * kSize, 0.0f);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
            const float tPlane = -ray.origin.y / ray.direction.y;
            const std::optional<float> tSphere = hitSphere(ray, center, radius);
            if (tSphere && *tSphere < tPlane) {
                mask.occluder[y * kSize + x] = true;
                continue;
            }
            const glm::vec3 p = ray.origin + tPlane * ray.direction;
            if (std::abs(p.x) > kPlaneHalf || std::abs(p.z) > kPlaneHalf) continue;
            const glm::vec3 toLight = light - p;
            const float d = glm::length(toLight);
            const std::optional<float> t = hitSphere(Ray{p, toLight / d}, center, radius);
            mask.plane[y * kSize + x] = t && *t < d ? 1 : 0;
            lit[y * kSize + x] = intensity * (toLight.y / d) / (d * d);
        }
    uint64_t compared = 0, shadowed = 0, mismatched = 0, acne = 0;
    float worstAcne = 1.0f; // the darkest lit pixel, as a fraction of its expected radiance
    for (int y = 0; y < int(kSize); ++y)
        for (int x = 0; x < int(kSize); ++x) {
            const int want = mask.plane[y * kSize + x];
            if (want < 0 || nearEdge(mask, x, y, 2)) continue;
            const float r = halfToFloat(result.hdr.data<uint16_t>()[(y * kSize + x) * 4]);
            const float expected = lit[y * kSize + x];
            ++compared;
            shadowed += want;
            mismatched += (r < 0.5f * expected ? 1 : 0) != want;
            acne += want == 0 && r < 0.99f * expected;
            if (want == 0) worstAcne = std::min(worstAcne, r / expected);
        }
    std::printf("[ measured ] point light: %llu plane pixels compared (not within 2 px of the "
                "edge), %llu shadowed, %llu mismatched, acne %llu (darkest lit pixel %.3f of "
                "its radiance)\n",
                (unsigned long long)compared, (unsigned long long)shadowed,
                (unsigned long long)mismatched, (unsigned long long)acne, worstAcne);
    EXPECT_GT(shadowed, 500u);
    EXPECT_EQ(mismatched, 0u);
    // Where a pixel quad straddles two cube faces the receiver-plane bias is off (lighting.glsl)
    // and the outer PCF taps of a steep receiver may darken it slightly: a few seam pixels.
    EXPECT_LE(acne, 40u);
    EXPECT_GT(worstAcne, 0.75f);
}

// The detectors detect: without depth bias the lit plane shows acne, and with a far too large
// bias the box's shadow comes loose from its base (peter-panning).
TEST_F(Shadows, BiasExtremesShowAcneAndPeterPanning) {
    const std::string box = kBox;
    const Mask mask = cpuMask(loadSceneText(sceneText(box), "box", ".").camera, hitUnitBox);
    auto run = [&](const char* what, float slope, float constant) {
        std::string text = sceneText(box);
        text.replace(text.find("shadow = true"), 13,
                     "shadow = true\nshadow_slope_bias = " + std::to_string(slope) +
                         "\nshadow_constant_bias = " + std::to_string(constant));
        const Comparison c =
            compare(renderHdr(ctx(), allocator(), loadSceneText(text, what, ".")), mask);
        print(what, c);
        return c;
    };
    EXPECT_GT(run("no bias", 0.0f, 0.0f).acne, 1000u);
    EXPECT_GT(run("huge bias", 100.0f, 10000.0f).gap, 5u);
}

TEST_F(Shadows, BoxOnPlaneHasNoContactGap) {
    const Scene scene = loadSceneText(sceneText(kBox), "shadow_box", testOutputDir());
    const Mask mask = cpuMask(scene.camera, hitUnitBox);
    const Comparison c = compare(renderHdr(ctx(), allocator(), scene), mask);
    print("box on plane", c);
    EXPECT_GT(c.shadowed, 250u);
    EXPECT_EQ(c.mismatched, 0u);
    EXPECT_EQ(c.gap, 0u);
    EXPECT_EQ(c.acne, 0u);
}

} // namespace
} // namespace texel::test
