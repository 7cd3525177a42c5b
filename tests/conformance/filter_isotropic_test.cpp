// When filter = "anisotropic" may bind a trilinear sampler instead (issue 24): trilinear against
// llvmpipe's anisotropic sampler, both against the CPU exact footprint (filter_reference.h), on a
// ground plane seen at pitches whose footprints have known anisotropy ratios (major / minor axis
// in texture space, 1 to 2), over three footprint sizes (0.7 to 2.8 texels across the minor axis,
// so every fraction of a mip level is drawn), and on the peer's quad view (turned 15 degrees).
// Both read the same image storage (linear RGBA16F, anisotropic's), so the sampler is all that
// differs. The table decides kIsotropicRatio (passes/material/footprint_anisotropy.h).
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "engine/render/builtin_textures.h"
#include "engine/render/color_texture_storage.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "passes/material/footprint_anisotropy.h"
#include "tests/conformance/filter_reference.h"
#include "tests/harness/gpu_test.h"

#include <cmath>
#include <cstdio>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;

// A ground plane (y = 0, 40 x 40) textured with `texture` (uv_scale `uvScale`), seen by `camera`.
Scene groundScene(const std::string& texture, double uvScale, const Camera& camera,
                  uint32_t width, uint32_t height, double planeScale = 20.0) {
    char text[1024];
    std::snprintf(text, sizeof text,
                  "name = \"ground\"\n[camera]\nfov = %.6f\nfar = 400\n[[mesh]]\nshape = "
                  "\"plane\"\nscale = [%.6f, 1.0, %.6f]\n[mesh.material]\ntexture = \"%s\"\n"
                  "uv_scale = [%.9f, %.9f]\nambient = 1.0\nspecular = 0.0\nfilter = "
                  "\"anisotropic\"\n[output]\nwidth = %u\nheight = %u\nbackground = [0.02, "
                  "0.02, 0.03]\n",
                  camera.fov, planeScale, planeScale, texture.c_str(), uvScale, uvScale, width,
                  height);
    Scene s = loadSceneText(text, "ground", ".");
    s.camera = camera;
    return s;
}

// Per pixel, the anisotropy ratio of its footprint (the exact footprint's quadrilateral as a
// parallelogram: its two mid-edge axes in texels, sigma_max / sigma_min); 0 off the plane.
std::vector<double> footprintRatios(const Scene& scene, const ref::PeriodicTexels& texels) {
    const MeshInstance& m = scene.meshes[0];
    const GroundPlane plane{glm::dvec3(m.translate), glm::dvec3(m.scale),
                            uvTransformOf(m.material), texels};
    const uint32_t w = scene.output.width, h = scene.output.height;
    std::vector<double> ratios(size_t(w) * h, 0.0);
    auto corner = [&](double x, double y) -> std::optional<glm::dvec2> {
        glm::dvec3 o, d;
        cornerRay(scene.camera, w, h, x, y, o, d);
        const double t = -o.y / d.y;
        if (!(d.y < 0 && t > 0)) return std::nullopt;
        return plane.texelAt(o + t * d, 1e-3);
    };
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const auto c0 = corner(x, y), c1 = corner(x + 1, y), c2 = corner(x + 1, y + 1),
                       c3 = corner(x, y + 1);
            if (!c0 || !c1 || !c2 || !c3) continue;
            const glm::dvec2 a = 0.5 * (*c1 - *c0 + *c2 - *c3), b = 0.5 * (*c3 - *c0 + *c2 - *c1);
            // Singular values of [a b]: |C| +- |K| of its conformal and anticonformal parts.
            const double cx = 0.5 * (a.x + b.y), cy = 0.5 * (a.y - b.x);
            const double kx = 0.5 * (a.x - b.y), ky = 0.5 * (a.y + b.x);
            const double c = std::hypot(cx, cy), k = std::hypot(kx, ky);
            ratios[size_t(y) * w + x] = c > k ? (c + k) / (c - k) : 1e9;
        }
    return ratios;
}

struct Accumulated {
    double sumTrilinear = 0, sumAnisotropic = 0; // squared channel errors, 0..1
    uint64_t channels = 0, differing = 0;
    double ratioMin = 1e9, ratioMax = 0;
    double rmse(double sum) const { return channels ? std::sqrt(sum / double(channels)) : 0.0; }
};

// The ground scene's picture with filter = `filter`.
struct Render {
    std::string filter = "anisotropic";
    ColorTextureStorage storage = ColorTextureStorage::Auto;
    bool isotropicWhenRound = true; // FrameRendererOptions::isotropicWhenRound
};

class FilterIsotropic : public GpuTest {
  protected:
    ImageData render(const Scene& scene, const Render& how) {
        Scene s = scene;
        for (MeshInstance& m : s.meshes)
            m.material.filter = how.filter;
        FrameRendererOptions options;
        options.colorTextureStorage = how.storage;
        options.isotropicWhenRound = how.isotropicWhenRound;
        FrameRenderer renderer(ctx(), allocator(), s, kDisplayFormat, options);
        return renderer.render().display;
    }

    // The scene drawn two ways (`hows`: sums "trilinear" for the first, "anisotropic" for the
    // second), each against the exact footprint over the plane's pixels, added to `acc`.
    void accumulate(const Scene& scene, const ref::PeriodicTexels& texels, Accumulated& acc,
                    const Render (&hows)[2]) {
        const FootprintReference reference =
            exactFootprintImage(scene, scene.camera, {texels}, 20000);
        const std::vector<double> ratios = footprintRatios(scene, texels);
        const ImageData pictures[2] = {render(scene, hows[0]), render(scene, hows[1])};
        const uint8_t* mask = reference.masks[0].data<uint8_t>();
        const uint8_t* exact = reference.display.data<uint8_t>();
        for (size_t i = 0; i < ratios.size(); ++i) {
            if (!mask[i]) continue;
            acc.ratioMin = std::min(acc.ratioMin, ratios[i]);
            acc.ratioMax = std::max(acc.ratioMax, ratios[i]);
            for (size_t k = i * 4; k < i * 4 + 3; ++k) {
                const double e = exact[k] / 255.0;
                const double t = pictures[0].data<uint8_t>()[k] / 255.0 - e;
                const double a = pictures[1].data<uint8_t>()[k] / 255.0 - e;
                acc.sumTrilinear += t * t, acc.sumAnisotropic += a * a, ++acc.channels;
            }
            for (size_t k = i * 4; k < i * 4 + 3; ++k)
                acc.differing += pictures[0].data<uint8_t>()[k] != pictures[1].data<uint8_t>()[k];
        }
    }
};

// The samplers alone: trilinear and anisotropic, both from anisotropic's RGBA16F image.
const Render kSamplers[2] = {{"trilinear", ColorTextureStorage::LinearF16, false},
                             {"anisotropic", ColorTextureStorage::LinearF16, false}};
// Production with the per-view choice, and the anisotropic sampler always.
const Render kProduction[2] = {{"anisotropic", ColorTextureStorage::Auto, true},
                               {"anisotropic", ColorTextureStorage::Auto, false}};

// The texture under test: rockwall (the peer's quad's stand-in, 512^2) when the assets are
// present, else the baked uv-grid (256^2); and baked:checker (256^2, high contrast).
struct TestTexture {
    std::string name;  // the scene's texture value
    ImageData image;   // its level 0, for the CPU reference
};

std::vector<TestTexture> testTextures() {
    std::vector<TestTexture> out;
    if (!assetsDir().empty()) {
        const std::string path = (assetsDir() / "rockwall" / "rockwall.jpg").string();
        out.push_back({path, loadImage(path, LoadOptions{PixelType::U8, ColorSpace::SRGB})});
    }
    for (const char* b : {"uv-grid", "checker"})
        out.push_back({std::string("baked:") + b, makeBuiltinTexture(b, 256)});
    return out;
}

// A camera 4 from the origin, pitched `pitchDegrees` below the horizon (90: straight down), fov 20.
Camera pitchedCamera(double pitchDegrees) {
    const double p = glm::radians(pitchDegrees);
    Camera c;
    c.fov = 20.0f;
    c.position = glm::vec3(0.0f, float(4.0 * std::sin(p)), float(4.0 * std::cos(p)));
    c.target = glm::vec3(0.0f);
    c.up = glm::vec3(0.0f, 0.0f, -1.0f); // never parallel to the view direction here
    c.near = 0.1f;
    c.far = 400.0f;
    return c;
}

TEST_F(FilterIsotropic, TrilinearAgainstAnisotropicByFootprintRatio) {
    const double kRatios[] = {1.0, 1.1, 1.25, 1.5, 2.0};
    const double kMinorTexels[] = {0.7, 1.41, 2.83};
    for (const TestTexture& tex : testTextures()) {
        const ref::PeriodicTexels texels = ref::texelsOfImage(tex.image);
        std::printf("[ measured ] %s (%ux%u), %ux%u, fov 20, RMSE of the display vs the exact "
                    "footprint over 3 footprint sizes (0.7-2.8 texels):\n",
                    tex.name.c_str(), tex.image.width, tex.image.height, kSize, kSize);
        std::printf("[ measured ] %-8s %-16s %10s %12s %10s\n", "ratio", "pixels' range",
                    "trilinear", "anisotropic", "tri/aniso");
        for (double r : kRatios) {
            const Camera camera = pitchedCamera(glm::degrees(std::asin(1.0 / r)));
            Accumulated acc;
            for (double s : kMinorTexels) {
                // The centre pixel's minor axis: 4 * pixel angle world units, s texels.
                const double pixelAngle = 2.0 * std::tan(glm::radians(10.0)) / kSize;
                const double texelsPerUnit = s / (4.0 * pixelAngle);
                const double uvScale = texelsPerUnit * 40.0 / tex.image.width;
                accumulate(groundScene(tex.name, uvScale, camera, kSize, kSize), texels, acc,
                           kSamplers);
            }
            std::printf("[ measured ] %-8.2f %6.3f - %-7.3f %10.5f %12.5f %10.3f\n", r,
                        acc.ratioMin, acc.ratioMax, acc.rmse(acc.sumTrilinear),
                        acc.rmse(acc.sumAnisotropic),
                        acc.rmse(acc.sumTrilinear) / acc.rmse(acc.sumAnisotropic));
            // kIsotropicRatio's reason: up to it, trilinear is the closer picture.
            if (r <= kIsotropicRatio) {
                EXPECT_LE(acc.rmse(acc.sumTrilinear), acc.rmse(acc.sumAnisotropic)) << r;
            }
        }
    }
}

// The peer's quad (its `texture` sample: a 2x2 quad 2.5 in front of a fov-60 camera turned 15
// degrees), as a ground plane seen from 15 degrees off its normal, at 320x180 with the texture
// scaled by 1/4 so that a pixel covers as many texels as at 1280x720 with uv 0..1.
Camera peerQuadCamera() {
    Camera c;
    c.fov = 60.0f;
    const double a = glm::radians(15.0);
    c.position = glm::vec3(float(2.5 * std::sin(a)), float(2.5 * std::cos(a)), 0.0f);
    c.target = glm::vec3(0.0f);
    c.up = glm::vec3(0.0f, 0.0f, -1.0f);
    return c;
}
Scene peerQuadScene(const TestTexture& tex) {
    return groundScene(tex.name, 0.25 * 512.0 / tex.image.width, peerQuadCamera(), 320, 180, 1.0);
}

TEST_F(FilterIsotropic, ThePeersQuadView) {
    for (const TestTexture& tex : testTextures()) {
        Accumulated acc;
        accumulate(peerQuadScene(tex), ref::texelsOfImage(tex.image), acc, kSamplers);
        std::printf("[ measured ] the peer's quad view, %s: ratios %.3f - %.3f, RMSE trilinear "
                    "%.5f, anisotropic %.5f (tri/aniso %.3f)\n",
                    tex.name.c_str(), acc.ratioMin, acc.ratioMax, acc.rmse(acc.sumTrilinear),
                    acc.rmse(acc.sumAnisotropic),
                    acc.rmse(acc.sumTrilinear) / acc.rmse(acc.sumAnisotropic));
    }
}

// Production (filter = "anisotropic", MaterialSamplers::bindings choosing per view) against the
// anisotropic sampler always: where the bound fires (the peer's quad; a plane seen head-on and
// at ratio 1.05) the picture is trilinear's, and no further from the exact footprint than the
// anisotropic one; where it does not (filter-plane's receding ground) it is the same picture.
TEST_F(FilterIsotropic, WhereTheBoundFiresThePictureIsAsCloseAsAnisotropic) {
    for (const TestTexture& tex : testTextures()) {
        const ref::PeriodicTexels texels = ref::texelsOfImage(tex.image);
        struct View {
            const char* name;
            Scene scene;
        };
        const double pixelAngle = 2.0 * std::tan(glm::radians(10.0)) / kSize;
        const double uvScale = 1.0 / (4.0 * pixelAngle) * 40.0 / tex.image.width; // 1 texel
        const View views[] = {
            {"the peer's quad", peerQuadScene(tex)},
            {"head-on, 1 texel", groundScene(tex.name, uvScale, pitchedCamera(90), kSize, kSize)},
            {"ratio 1.05, 1 texel",
             groundScene(tex.name, uvScale, pitchedCamera(glm::degrees(std::asin(1 / 1.05))),
                         kSize, kSize)},
        };
        for (const View& v : views) {
            SCOPED_TRACE(tex.name + ", " + v.name);
            Accumulated acc;
            accumulate(v.scene, texels, acc, kProduction);
            const double chosen = acc.rmse(acc.sumTrilinear), aniso = acc.rmse(acc.sumAnisotropic);
            std::printf("[ measured ] %s, %s: production RMSE %.5f, anisotropic always %.5f "
                        "(%.3f); %.1f %% of channels differ\n",
                        tex.name.c_str(), v.name, chosen, aniso, chosen / aniso,
                        100.0 * double(acc.differing) / double(acc.channels));
            EXPECT_GT(acc.differing, 0u) << "the trilinear sampler was not bound";
            EXPECT_LE(chosen, aniso);
        }
    }
}

TEST_F(FilterIsotropic, AGrazingPlaneKeepsTheAnisotropicSampler) {
    const Scene scene = loadScene("filter-plane", {"output.width=256", "output.height=128",
                                                   "material.filter=anisotropic"});
    const ImageData production = render(scene, kProduction[0]);
    const ImageData always = render(scene, kProduction[1]);
    const ImageDiff d = compareImages(production, always, 0.0);
    std::printf("[ measured ] filter-plane, anisotropic: production vs the anisotropic sampler "
                "always: max %.4f\n", d.maxAbs);
    EXPECT_EQ(d.maxAbs, 0.0);
}

} // namespace
} // namespace texel::test
