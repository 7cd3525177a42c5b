// Silhouettes on curved surfaces (parallax_silhouette = "exact"): steep, pom and relief on the
// built-in sphere and cylinder with a relief carved below the mesh (height_bias = -1), against a
// CPU ray march of the exactly displaced solid, radius 1 + F(u, v) (displacement_reference.h,
// written from the shapes' documented maps, not from the shader): per pixel, whether the ray meets
// it (coverage), where (its height above the base, and its (u, v) from the depth the GPU wrote at
// the hit) and at what view distance.
//  - Coverage: pixels where the GPU (drawn or not: the depth buffer) and the reference disagree,
//    as a % of the silhouette band (rays passing within the relief's depth of the base surface:
//    the only pixels the relief can add or remove) and per pixel of the reference's outline.
//    Without silhouettes the outline is the mesh's and every carved notch is a mismatch.
//  - Inside (both hit, away from the sphere's poles where u is undefined): the hit's height
//    error (object units), its uv error in texels of a 256-texel tile and its view distance.
#include "tests/conformance/displacement_reference.h"
#include "tests/conformance/parallax_reference.h"
#include "tests/conformance/silhouette_shadow_scene.h"

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxSilhouette : public GpuTest {};

constexpr double kScale = 0.1; // height_scale; height_bias = -1: the relief in r in [0.9, 1]

struct Shell {
    std::string shape, field;
    glm::dvec2 uvScale;
    // The reference solid's hit and the (u, v) of a point.
    std::function<std::optional<double>(glm::dvec3, glm::dvec3)> hit;
    std::function<glm::dvec2(glm::dvec3)> uvAt;
    // Whether the ray meets the undisplaced solid of radius `radius` (the band's test).
    std::function<bool(const Ray&, double radius)> meets;
    // The hit's tolerances' factor (the torus: texels ~5x denser per unit of surface at its
    // inner equator than the sphere's, and longer spans through a shell a third of its tube).
    double looseness = 1.0;
};

std::string shellScene(const Shell& s, const std::string& method, const std::string& keys) {
    char uv[96];
    std::snprintf(uv, sizeof uv, "[%.9g, %.9g]", s.uvScale.x, s.uvScale.y);
    return "technique = \"" + method +
           "\"\n[camera]\nposition = [0.0, 0.6, 3.2]\ntarget = [0.0, 0.0, 0.0]\nfov = 40\n"
           "[[light]]\ntype = \"directional\"\ndirection = [-0.4, -1.0, -0.5]\n"
           "[[mesh]]\nshape = \"" +
           s.shape +
           "\"\n[mesh.material]\ntexture = \"checker\"\nambient = 0.0\nspecular = 0.0\n"
           "uv_scale = " +
           uv + "\nheight = \"" + s.field +
           "\"\nheight_scale = 0.1\nheight_bias = -1.0\nparallax_view = \"hit\"\n" + keys +
           "\n[output]\nwidth = 128\nheight = 128\nbackground = [0.0, 0.0, 0.0]\n";
}

// The reference per pixel: nullopt where its ray misses the displaced solid.
std::vector<std::optional<double>> referenceHits(const Shell& s, const Camera& cam) {
    std::vector<std::optional<double>> out(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(cam, kSize, kSize, x, y);
            out[y * kSize + x] = s.hit(glm::dvec3(r.origin), glm::dvec3(r.direction));
        }
    return out;
}

double wrapped(double a) {
    return a - std::round(a);
}

struct Measured {
    size_t band = 0, outline = 0, mismatch = 0, inside = 0;
    double heightMean = 0, uvMean = 0, uvP95 = 0, depthMean = 0, depthMax = 0;
};

// The silhouette band: rays passing within the relief's depth (and 0.01) of the base surface,
// the only pixels the relief can add or remove.
std::vector<bool> bandOf(const Shell& s, const Camera& cam) {
    std::vector<bool> band(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(cam, kSize, kSize, x, y);
            band[y * kSize + x] = s.meets(r, 1.0 + 0.01) && !s.meets(r, 1.0 - kScale - 0.01);
        }
    return band;
}

Measured measureShell(const Shell& s, const Camera& cam,
                      const std::vector<std::optional<double>>& want, const std::vector<bool>& band,
                      const RenderResult& gpu, bool depthWritten) {
    Measured m;
    const glm::dvec3 eye(cam.position);
    const glm::dvec3 forward = glm::normalize(glm::dvec3(cam.target - cam.position));
    auto refCovered = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < int(kSize) && y < int(kSize) &&
               want[size_t(y) * kSize + size_t(x)].has_value();
    };
    std::vector<double> uvErrors;
    double height = 0, depth = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(cam, kSize, kSize, x, y);
            const bool inBand = band[y * kSize + x];
            const std::optional<double>& t = want[y * kSize + x];
            const glm::dvec4 h = texelOf(gpu.hdr, x, y);
            // Drawn: the depth buffer's clear value (1, the far plane) was replaced.
            const double stored = double(gpu.depth.data<float>()[y * kSize + x]);
            const bool drawn = stored < 1.0;
            m.band += inBand;
            if (t && !(refCovered(int(x) - 1, int(y)) && refCovered(int(x) + 1, int(y)) &&
                       refCovered(int(x), int(y) - 1) && refCovered(int(x), int(y) + 1)))
                ++m.outline;
            m.mismatch += drawn != t.has_value();
            if (!drawn || !t) continue;
            const glm::dvec3 d(r.direction);
            const glm::dvec3 p = eye + *t * d;
            if (s.shape == "sphere" && std::abs(p.y) > 0.9) continue; // u undefined at the poles
            ++m.inside;
            const double rho = std::hypot(p.x, p.z);
            const double above = s.shape == "sphere"     ? glm::length(p) - 1.0
                                 : s.shape == "cylinder" ? rho - 1.0
                                                         : std::hypot(rho - 0.7, p.y) - 0.3;
            height += std::abs(h.z - above);
            if (!depthWritten) continue;
            // The GPU's hit: its view distance along the forward axis, back along the ray.
            const double n = cam.near, f = cam.far;
            const double z = f * n / (f - stored * (f - n));
            const double want = glm::dot(p - eye, forward);
            depth += std::abs(z - want);
            m.depthMax = std::max(m.depthMax, std::abs(z - want));
            const glm::dvec3 q = eye + d * (z / glm::dot(d, forward));
            const glm::dvec2 ds = (s.uvAt(q) - s.uvAt(p)) * s.uvScale;
            uvErrors.push_back(256.0 * glm::length(glm::dvec2(wrapped(ds.x), wrapped(ds.y))));
        }
    if (m.inside > 0) m.heightMean = height / double(m.inside);
    if (!uvErrors.empty()) {
        double sum = 0;
        for (double e : uvErrors)
            sum += e;
        m.uvMean = sum / double(uvErrors.size());
        m.uvP95 = percentile(uvErrors, 0.95);
        m.depthMean = depth / double(uvErrors.size());
    }
    return m;
}

void runShell(Context& ctx, Allocator& allocator, const Shell& s) {
    const Scene refScene =
        loadSceneText(shellScene(s, "relief", ""), "parallax_silhouette_ref", testOutputDir());
    const std::vector<std::optional<double>> want = referenceHits(s, refScene.camera);
    const std::vector<bool> band = bandOf(s, refScene.camera);
    for (const char* method : {"steep", "pom", "relief"})
        for (bool silhouette : {false, true})
            for (bool depth : {false, true}) {
                const std::string keys =
                    std::string("parallax_silhouette = \"") + (silhouette ? "exact" : "none") +
                    "\"\nparallax_depth = " + (depth ? "true" : "false") + "\nparallax_steps = 32";
                const Scene scene = loadSceneText(shellScene(s, method, keys),
                                                  "parallax_silhouette", testOutputDir());
                FrameRenderer renderer(ctx, allocator, scene);
                RenderRequest request;
                request.readHdr = true;
                request.readDepth = true;
                const RenderResult gpu = renderer.render(request);
                const Measured m = measureShell(s, scene.camera, want, band, gpu, depth);
                const double ofBand = 100.0 * double(m.mismatch) / double(m.band);
                const double perOutline = double(m.mismatch) / double(m.outline);
                std::printf("[ measured ] %-8s %-4s %-6s silhouette %-4s depth %-3s: coverage "
                            "mismatch %zu px = %.2f %% of the %zu-px band, %.2f px per outline "
                            "px (%zu); inside %zu px: height error %.5f",
                            s.shape.c_str(), s.field.c_str(), method, silhouette ? "on" : "off",
                            depth ? "on" : "off", m.mismatch, ofBand, m.band, perOutline, m.outline,
                            m.inside, m.heightMean);
                if (depth)
                    std::printf(", uv error mean %.3f p95 %.3f texels (256/tile), view distance "
                                "error mean %.5f max %.4f",
                                m.uvMean, m.uvP95, m.depthMean, m.depthMax);
                std::printf("\n");
                ASSERT_GT(m.band, 1000u);
                ASSERT_GT(m.inside, 3000u);
                // Steep stops at the first sample under the field: half a layer off.
                const double loose = (std::string(method) == "steep" ? 4.0 : 1.0) * s.looseness;
                if (silhouette) {
                    EXPECT_LT(ofBand, 2.0) << method;
                    EXPECT_LT(perOutline, 0.1) << method;
                    EXPECT_LT(m.heightMean, 0.001 * loose) << method;
                    if (depth) {
                        EXPECT_LT(m.uvMean, 0.5 * loose) << method;
                        EXPECT_LT(m.uvP95, 1.5 * loose) << method;
                        EXPECT_LT(m.depthMean, 0.002 * loose) << method;
                    }
                } else {
                    // The mesh's outline: the carved notches are all drawn.
                    EXPECT_GT(ofBand, 15.0) << method;
                }
            }
}

bool meetsSphere(const Ray& r, double radius) {
    const glm::dvec3 o(r.origin), d(r.direction);
    return glm::length(o - glm::dot(o, d) * d) < radius;
}

// The cylinder |xz| <= radius, |y| <= 1: the line's span inside the infinite cylinder overlaps
// its span in the slab.
bool meetsCylinder(const Ray& r, double radius) {
    const glm::dvec3 o(r.origin), d(r.direction);
    const glm::dvec2 q(o.x, o.z), e(d.x, d.z);
    const double a = glm::dot(e, e), b = glm::dot(q, e), c = glm::dot(q, q) - radius * radius;
    const double disc = b * b - a * c;
    if (a < 1e-18 || disc < 0) return false;
    const double t0 = (-b - std::sqrt(disc)) / a, t1 = (-b + std::sqrt(disc)) / a;
    const double y0 = (-1.0 - o.y) / d.y, y1 = (1.0 - o.y) / d.y;
    return std::max(t0, std::min(y0, y1)) < std::min(t1, std::max(y0, y1));
}

TEST_F(ParallaxSilhouette, CarvedSphereOutlineMatchesDisplacedSphere) {
    displace::DisplacedSphere sphere;
    sphere.field.name = "box";
    sphere.field.uvScale = {8, 4};
    sphere.field.scale = kScale;
    sphere.field.bias = -1.0;
    Shell s{"sphere",
            "box",
            {8, 4},
            [sphere](glm::dvec3 o, glm::dvec3 d) { return sphere.hit(o, d); },
            [sphere](glm::dvec3 p) { return sphere.uvAt(p); },
            meetsSphere};
    runShell(ctx(), allocator(), s);
}

TEST_F(ParallaxSilhouette, CarvedCylinderOutlineMatchesDisplacedCylinder) {
    displace::DisplacedCylinder cylinder;
    cylinder.field.name = "sine";
    cylinder.field.uvScale = {6, 2};
    cylinder.field.scale = kScale;
    cylinder.field.bias = -1.0;
    Shell s{"cylinder",
            "sine",
            {6, 2},
            [cylinder](glm::dvec3 o, glm::dvec3 d) { return cylinder.hit(o, d); },
            [cylinder](glm::dvec3 p) { return cylinder.uvAt(p); },
            meetsCylinder};
    runShell(ctx(), allocator(), s);
}

// The shadow caster marches the light's ray through the shell likewise: the carved sphere's
// shadow on a floor has the relief's notched outline, against the reference's shadow test (a
// floor point is in shadow when the ray toward the light meets the displaced solid), not the
// mesh's round one. Shadow maps offset and blur an edge by a few of their texels (PCF, bias), so
// the comparison leaves out pixels within 2 px of the reference's edge.
TEST_F(ParallaxSilhouette, CasterShadowHasTheReliefsOutline) {
    constexpr uint32_t kShadowSize = 160;
    const glm::dvec3 centre = kShadowSphereCentre, toLight = kShadowToLight;
    displace::DisplacedSphere sphere;
    sphere.centre = centre;
    sphere.field = {"box", {8, 4}, 0.15, -1.0};
    const std::string base = "technique = \"relief\"\n" + std::string(kShadowCameraSunAndFloor) +
                             R"([[mesh]]
shape = "sphere"
translate = [0.0, 1.4, 0.0]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
uv_scale = [8.0, 4.0]
height = "box"
height_scale = 0.15
height_bias = -1.0
)";
    const std::string output =
        "[output]\nwidth = 160\nheight = 160\nbackground = [0.0, 0.0, 0.0]\n";
    const Scene refScene =
        loadSceneText(base + output, "parallax_silhouette_shadow_ref", testOutputDir());
    std::vector<int> want(kShadowSize * kShadowSize, -1); // -1 not the floor, 0 lit, 1 shadowed
    std::vector<bool> round(want.size(), false);
    size_t shadowPixels = 0;
    for (uint32_t y = 0; y < kShadowSize; ++y)
        for (uint32_t x = 0; x < kShadowSize; ++x) {
            const Ray r = pixelRay(refScene.camera, kShadowSize, kShadowSize, x, y);
            const glm::dvec3 o(r.origin), d(r.direction);
            const double tPlane = -o.y / d.y;
            if (tPlane <= 0) continue;
            const glm::dvec3 p = o + tPlane * d;
            if (std::abs(p.x) > 3.0 || std::abs(p.z) > 3.0) continue;
            const glm::dvec3 q = o - centre;
            const double b = glm::dot(q, d), c = glm::dot(q, q) - 1.01 * 1.01;
            if (b * b - c >= 0) continue; // the sphere's outline, either version
            const glm::dvec3 pc = p - centre;
            const double bl = glm::dot(pc, toLight), cl = glm::dot(pc, pc) - 1.0;
            const size_t i = y * kShadowSize + x;
            want[i] = sphere.hit(p, toLight, 2e-3).has_value();
            round[i] = bl * bl - cl >= 0 && -bl > 0;
            shadowPixels += want[i];
        }
    auto nearEdge = [&](int x, int y) {
        const int v = want[size_t(y) * kShadowSize + size_t(x)];
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= int(kShadowSize) || ny >= int(kShadowSize)) continue;
                const int w = want[size_t(ny) * kShadowSize + size_t(nx)];
                if (w >= 0 && w != v) return true;
            }
        return false;
    };
    const double lit = toLight.y; // N.L on the floor: white, intensity 1
    struct Case {
        const char* label;
        bool exact;
        const char* keys;
    };
    for (const Case& k :
         {Case{"silhouette off", false, "parallax_silhouette = \"none\"\n"},
          Case{"silhouette on, depth off", true, "parallax_silhouette = \"exact\"\n"},
          Case{"silhouette on, depth on", true,
               "parallax_silhouette = \"exact\"\nparallax_depth = true\n"}}) {
        const char* keys = k.keys;
        const Scene scene =
            loadSceneText(base + keys + output, "parallax_silhouette_shadow", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        size_t compared = 0, wrong = 0, wrongRound = 0;
        for (uint32_t y = 0; y < kShadowSize; ++y)
            for (uint32_t x = 0; x < kShadowSize; ++x) {
                const size_t i = y * kShadowSize + x;
                if (want[i] < 0 || nearEdge(int(x), int(y))) continue;
                const uint16_t* px = hdr.data<uint16_t>() + i * 4;
                const bool gpu = double(halfToFloat(px[0])) < 0.5 * lit;
                ++compared;
                wrong += gpu != (want[i] == 1);
                wrongRound += gpu != round[i];
            }
        std::printf("[ measured ] caster, %s: %zu floor px compared (%zu shadowed in the "
                    "reference), %zu differ from the relief's shadow (%.2f %%), %zu from the "
                    "mesh's round one\n",
                    k.label, compared, shadowPixels, wrong,
                    100.0 * double(wrong) / double(compared), wrongRound);
        ASSERT_GT(shadowPixels, 500u);
        if (k.exact) {
            EXPECT_GT(wrongRound, 50u) << k.label; // the notches are there to see
            EXPECT_LT(double(wrong), 0.1 * double(wrongRound)) << k.label;
        } else {
            EXPECT_LT(double(wrongRound), 0.1 * double(wrong)) << k.label;
        }
    }
}

// The torus: its span is searched for along the ray (not a quadric) and its march starts at
// the mesh. The same camera, a little above the torus's plane: the relief's outline on the outer
// equator, and where the ray crosses the tube twice, the second crossing behind a gap.
TEST_F(ParallaxSilhouette, CarvedTorusOutlineMatchesDisplacedTorus) {
    displace::DisplacedTorus torus;
    torus.field.name = "box";
    torus.field.uvScale = {16, 4};
    torus.field.scale = kScale;
    torus.field.bias = -1.0;
    // The undisplaced tube of radius `radius`, marched (a quartic otherwise).
    auto meetsTube = [](const Ray& r, double radius) {
        const glm::dvec3 o(r.origin), d(r.direction);
        const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.1 * 1.1, disc = b * b - c;
        if (disc < 0) return false;
        for (double t = -b - std::sqrt(disc); t < -b + std::sqrt(disc); t += 2e-3) {
            const glm::dvec3 p = o + t * d;
            if (std::hypot(std::hypot(p.x, p.z) - 0.7, p.y) < radius) return true;
        }
        return false;
    };
    Shell s{"torus",
            "box",
            {16, 4},
            [torus](glm::dvec3 o, glm::dvec3 d) { return torus.hit(o, d); },
            [torus](glm::dvec3 p) { return torus.uvAt(p); },
            [meetsTube](const Ray& r, double radius) { return meetsTube(r, radius - 0.7); },
            5.0};
    runShell(ctx(), allocator(), s);
}

} // namespace
} // namespace texel::test
