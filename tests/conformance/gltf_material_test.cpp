// glTF material data on lavapipe (validation on), each against a CPU expectation at pixels made
// from the numbers the test wrote into its own small glTF files (gltf_quads.h), not from the
// loader's output: alphaMode MASK at its cutoff (which texels pass is known per texel), BLEND
// (three squares composited back to front although the file lists the nearest first),
// doubleSided (a square seen from behind: lit with its flipped normal, or culled; a mirrored
// node's square still faces its front), occlusionTexture on the ambient term and
// emissiveTexture times emissiveFactor added. Pixels are cast as rays to the squares' planes
// (camera_rays.h); those within a pixel of a texel or square edge are left out.
#include "engine/io/color.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/gltf_quads.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 96;

// An unlit scene (no light, ambient 1, no specular) or one lit by `light` (a [[light]] table),
// the camera at `eye` looking at the origin.
Scene quadScene(const std::filesystem::path& file, const std::string& name, glm::vec3 eye,
                const std::string& light = "", float ambient = 1.0f) {
    return loadSceneText("[camera]\nposition = [" + std::to_string(eye.x) + ", " +
                             std::to_string(eye.y) + ", " + std::to_string(eye.z) +
                             "]\ntarget = [0.0, 0.0, 0.0]\nfov = 45\n" + light +
                             "\n[[mesh]]\nfile = \"" + file.string() +
                             "\"\n[mesh.material]\nambient = " + std::to_string(ambient) +
                             "\nspecular = 0.0\n[output]\nwidth = 96\nheight = 96\n"
                             "background = [0.0, 0.0, 0.0]\n",
                         name, testOutputDir());
}

// Where the pixel's ray meets the plane z = `z`, if it does in front of the eye.
std::optional<glm::dvec3> hitPlane(const Ray& r, double z) {
    if (std::abs(r.direction.z) < 1e-9) return std::nullopt;
    const double t = (z - r.origin.z) / r.direction.z;
    if (t <= 0) return std::nullopt;
    return glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
}

glm::dvec3 displayOf(const ImageData& image, uint32_t x, uint32_t y) {
    const uint8_t* p = image.data<uint8_t>() + (size_t(y) * image.width + x) * 4;
    return glm::dvec3(p[0], p[1], p[2]);
}

// The 8-bit sRGB value of linear radiance (clamped), as the tonemap pass stores it.
glm::dvec3 encoded(glm::dvec3 linear) {
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c)
        out[c] = std::round(255.0 * linearToSrgb(float(std::clamp(linear[c], 0.0, 1.0))));
    return out;
}

struct Compared {
    int checked = 0, wrong = 0;
    double maxError = 0;
};

// Every pixel `expect` has a value for (nullopt: left out), against the GPU's within `tolerance`
// (8-bit units).
Compared compare(const Scene& scene, const ImageData& gpu, double tolerance,
                 const std::function<std::optional<glm::dvec3>(const Ray&)>& expect) {
    Compared c;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const std::optional<glm::dvec3> want =
                expect(pixelRay(scene.camera, kSize, kSize, x, y));
            if (!want) continue;
            const glm::dvec3 got = displayOf(gpu, x, y);
            double e = 0;
            for (int k = 0; k < 3; ++k)
                e = std::max(e, std::abs(got[k] - (*want)[k]));
            ++c.checked;
            if (e > tolerance && c.wrong < 6)
                std::printf(
                    "    pixel (%u, %u): GPU (%.0f, %.0f, %.0f), expected (%.0f, %.0f, %.0f)\n", x,
                    y, got.x, got.y, got.z, want->x, want->y, want->z);
            c.wrong += e > tolerance;
            c.maxError = std::max(c.maxError, e);
        }
    return c;
}

// A pixel whose hit is within `margin` of a multiple of `step` (texel or square edges) is left
// out: a pixel is about 0.035 units wide on these planes.
bool nearEdge(double s, double step, double margin = 0.05) {
    const double f = s / step;
    return std::abs(f - std::round(f)) * step < margin;
}

class GltfMaterial : public GpuTest {};

// Four texels of alpha 0.25, 0.45, 0.55, 0.9 (white, so PNG's alpha association cannot change
// them) on a NEAREST sampler, baseColorFactor (1, 0.5, 0.25): with alphaCutoff c a texel shows
// exactly when alpha >= c, else the background. Cutoffs 0.5 (glTF's default) and 0.35.
TEST_F(GltfMaterial, MaskDiscardsTheTexelsBelowTheCutoff) {
    const double alphas[4] = {64 / 255.0, 115 / 255.0, 140 / 255.0, 230 / 255.0};
    QuadImage image{4, 1, {}, 0};
    for (double a : alphas)
        image.texels.push_back({255, 255, 255, uint8_t(std::lround(a * 255))});
    for (double cutoff : {0.5, 0.35}) {
        const std::string name = "gltf_mask_" + std::to_string(int(cutoff * 100));
        SCOPED_TRACE(name);
        const std::string material =
            R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0},"baseColorFactor":[1,0.5,0.25,1]},"alphaMode":"MASK")" +
            (cutoff != 0.5 ? R"(,"alphaCutoff":)" + std::to_string(cutoff) : std::string()) + "}";
        const Scene scene =
            quadScene(writeQuads(name, {{1, 0, glm::vec3(1), material}}, {image}), name, {0, 0, 3});
        ASSERT_EQ(scene.meshes.at(0).material.params.choice("alpha_mode"), "mask");
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        int shown = 0;
        const Compared c = compare(scene, gpu, 1.0, [&](const Ray& r) -> std::optional<glm::dvec3> {
            const auto p = hitPlane(r, 0.0);
            if (!p || std::abs(p->y) > 0.95 || nearEdge(p->x + 1.0, 0.5) || std::abs(p->x) > 0.95)
                return std::nullopt;
            const int texel = std::clamp(int((p->x + 1.0) / 2.0 * 4.0), 0, 3);
            if (alphas[texel] < cutoff) return glm::dvec3(0.0);
            ++shown;
            return encoded({1.0, 0.5, 0.25});
        });
        std::printf("[ measured ] %s: %d of %d pixels off (max %.0f / 255), %d shown\n",
                    name.c_str(), c.wrong, c.checked, c.maxError, shown);
        EXPECT_GT(c.checked, 3000);
        EXPECT_GT(shown, c.checked / 3);
        EXPECT_EQ(c.wrong, 0);
    }
}

// Three squares: an opaque blue one (side 2.4, z = -1) behind a green (side 1.6, z = -0.5) and
// a red (side 0.8, z = 0) one, both BLEND at alpha 0.5, the file listing red first. Back to
// front: c = blue, then c = 0.5 green + 0.5 c, then c = 0.5 red + 0.5 c, per region.
TEST_F(GltfMaterial, BlendComposesBackToFront) {
    const std::string blue = R"({"pbrMetallicRoughness":{"baseColorFactor":[0,0,1,1]}})";
    const std::string green =
        R"({"pbrMetallicRoughness":{"baseColorFactor":[0,1,0,0.5]},"alphaMode":"BLEND"})";
    const std::string red =
        R"({"pbrMetallicRoughness":{"baseColorFactor":[1,0,0,0.5]},"alphaMode":"BLEND"})";
    const std::filesystem::path file = writeQuads("gltf_blend", {{0.4f, 0, glm::vec3(1), red},
                                                                 {0.8f, -0.5f, glm::vec3(1), green},
                                                                 {1.2f, -1, glm::vec3(1), blue}});
    const Scene scene = quadScene(file, "gltf_blend", {0, 0, 3});
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;
    const struct {
        double z, half;
        glm::dvec3 color;
        double alpha;
    } layers[] = {{-1, 1.2, {0, 0, 1}, 1}, {-0.5, 0.8, {0, 1, 0}, 0.5}, {0, 0.4, {1, 0, 0}, 0.5}};
    int regions[4] = {};
    const Compared c = compare(scene, gpu, 2.0, [&](const Ray& r) -> std::optional<glm::dvec3> {
        glm::dvec3 color(0.0);
        int covered = 0;
        for (const auto& l : layers) { // farthest first: the reference's own order
            const auto p = hitPlane(r, l.z);
            if (!p) continue;
            const double m = std::max(std::abs(p->x), std::abs(p->y));
            if (std::abs(m - l.half) < 0.05) return std::nullopt;
            if (m > l.half) continue;
            color = l.alpha * l.color + (1.0 - l.alpha) * color;
            ++covered;
        }
        ++regions[covered];
        return encoded(color);
    });
    std::printf("[ measured ] blend: %d of %d pixels off (max %.0f / 255); pixels under 0/1/2/3 "
                "squares: %d %d %d %d\n",
                c.wrong, c.checked, c.maxError, regions[0], regions[1], regions[2], regions[3]);
    EXPECT_GT(regions[3], 300);
    EXPECT_GT(regions[2], 300);
    EXPECT_EQ(c.wrong, 0);
}

// A square (albedo 0.5) seen from behind (the eye at -Z), lit by a directional light travelling
// along +Z (from the eye's side), ambient 0.1: doubleSided shows its back lit with the flipped
// normal, 0.5 (0.1 + 1) = 0.55; single-sided culls it (the background). A node scaled by
// (-1, 1, 1) mirrors the square's winding (glTF 2.0 3.7.4: its front is still +Z), so from +Z
// it is shown and lit, from -Z culled.
TEST_F(GltfMaterial, DoubleSidedLightsTheBackFaceAndSingleSidedCullsIt) {
    const std::string light = "[[light]]\ntype = \"directional\"\ndirection = [0.0, 0.0, DIR]\n";
    const struct {
        const char* name;
        bool doubleSided;
        float scaleX, eyeZ;
        bool shown;
    } cases[] = {{"gltf_two_sided_back", true, 1, -3, true},
                 {"gltf_one_sided_back", false, 1, -3, false},
                 {"gltf_mirrored_front", false, -1, 3, true},
                 {"gltf_mirrored_back", false, -1, -3, false}};
    for (const auto& k : cases) {
        SCOPED_TRACE(k.name);
        const std::string material =
            R"({"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.5,0.5,1],"metallicFactor":0},"doubleSided":)" +
            std::string(k.doubleSided ? "true" : "false") + "}";
        std::string lit = light;
        lit.replace(lit.find("DIR"), 3, k.eyeZ > 0 ? "-1.0" : "1.0");
        const Scene scene =
            quadScene(writeQuads(k.name, {{1, 0, glm::vec3(k.scaleX, 1, 1), material}}), k.name,
                      {0, 0, k.eyeZ}, lit, 0.1f);
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        const Compared c = compare(scene, gpu, 1.0, [&](const Ray& r) -> std::optional<glm::dvec3> {
            const auto p = hitPlane(r, 0.0);
            if (!p) return std::nullopt;
            const double m = std::max(std::abs(p->x), std::abs(p->y));
            if (std::abs(m - 1.0) < 0.05) return std::nullopt;
            if (m > 1.0 || !k.shown) return glm::dvec3(0.0);
            return encoded(glm::dvec3(0.5 * (0.1 + 1.0)));
        });
        std::printf("[ measured ] %s: %d of %d pixels off (max %.0f / 255)\n", k.name, c.wrong,
                    c.checked, c.maxError);
        EXPECT_GT(c.checked, 6000);
        EXPECT_EQ(c.wrong, 0);
    }
}

// Unlit (ambient 1): radiance = albedo (1 + s (ao - 1)) + emissiveFactor * emissive texel, with
// a 2 x 1 occlusion texture (red 64 and 255; green and blue differ, so only red may be read),
// strength s = 0.5, and a 2 x 2 emissive texture (sRGB, decoded by the reference's own EOTF).
TEST_F(GltfMaterial, OcclusionDarkensTheAmbientAndEmissionAdds) {
    const QuadImage occlusion{2, 1, {{64, 200, 10, 255}, {255, 0, 90, 255}}, 0};
    const QuadImage emissive{
        2, 2, {{255, 0, 0, 255}, {0, 128, 0, 255}, {0, 0, 255, 255}, {64, 64, 64, 255}}, 0};
    const glm::dvec3 albedo(0.4, 0.3, 0.2), factor(0.5, 0.6, 0.7);
    const std::string material =
        R"({"pbrMetallicRoughness":{"baseColorFactor":[0.4,0.3,0.2,1]},"occlusionTexture":{"index":0,"strength":0.5},"emissiveTexture":{"index":1},"emissiveFactor":[0.5,0.6,0.7]})";
    const Scene scene =
        quadScene(writeQuads("gltf_occlusion_emission", {{1, 0, glm::vec3(1), material}},
                             {occlusion, emissive}),
                  "gltf_occlusion_emission", {0, 0, 3});
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;
    const Compared c = compare(scene, gpu, 1.0, [&](const Ray& r) -> std::optional<glm::dvec3> {
        const auto p = hitPlane(r, 0.0);
        if (!p || std::abs(p->x) > 0.95 || std::abs(p->y) > 0.95 || nearEdge(p->x, 1.0) ||
            nearEdge(p->y, 1.0))
            return std::nullopt;
        const double u = (p->x + 1.0) / 2.0, v = (1.0 - p->y) / 2.0;
        const double ao = occlusion.texels[u < 0.5 ? 0 : 1].r / 255.0;
        const glm::u8vec4 e = emissive.texels[(v < 0.5 ? 0 : 2) + (u < 0.5 ? 0 : 1)];
        glm::dvec3 glow;
        for (int k = 0; k < 3; ++k)
            glow[k] = factor[k] * srgbToLinear(float(e[k]) / 255.0f);
        return encoded(albedo * (1.0 + 0.5 * (ao - 1.0)) + glow);
    });
    std::printf("[ measured ] occlusion + emission: %d of %d pixels off (max %.0f / 255)\n",
                c.wrong, c.checked, c.maxError);
    EXPECT_GT(c.checked, 4000);
    EXPECT_EQ(c.wrong, 0);
}

} // namespace
} // namespace texel::test
