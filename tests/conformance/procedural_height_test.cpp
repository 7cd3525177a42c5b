// A procedural height for every height technique (passes/procedural/procedural_height.h):
// height = "solid" in the normal technique and the parallax family is the material's solid
// texture baked once at upload into a 2D height image over one tile of s, and texture =
// "spectral"'s 1/f^beta field is the height image of every technique. Checked on lavapipe
// against CPU code: the baked image against the CPU evaluation of the same function at its
// texel centres (engine/reference/solid_textures.h, fourier_sines.h, in double); relief and the
// normal technique with the baked height against the same techniques given the CPU's field as
// an image file; the spectral height's radially averaged power spectrum against 1/f^beta.
#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "engine/reference/fourier_sines.h"
#include "engine/reference/fourier_spectrum.h"
#include "engine/reference/solid_textures.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/solid_texture.h"
#include "passes/frame/frame_renderer.h"
#include "passes/procedural/procedural_height.h"
#include "passes/technique.h"
#include "tests/conformance/baked_height_scene.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/solid_reference_params.h"
#include "tests/conformance/spectral_readback.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace texel::test {
namespace {

class ProceduralHeight : public GpuTest {
  protected:
    // Level 0 of the draw's height image, channel R, row-major (RGBA32F or RGBA16F).
    std::vector<double> heightImage(const FrameRenderer& renderer, uint32_t& size) {
        std::vector<double> out;
        for (const glm::dvec4& t : readBakedHeight(ctx(), allocator(), renderer, size))
            out.push_back(t.r);
        return out;
    }
};

// A plane at 55 degrees, one tile of s on it (uv_scale 1), lit by a directional light.
// `material` holds texture, height and their keys.
std::string planeText(const std::string& technique, const std::string& material) {
    return heightSceneText(technique, material);
}

Scene planeScene(const std::string& technique, const std::string& material) {
    return heightScene(technique, material);
}

// Integer frequencies in s (periodic over the tile), a turned solid frame: the bake must apply it.
const char* kSines = R"(texture = "sines"
solid_space = "uv"
solid_rotate = [0.0, 0.0, 90.0]
sines_frequencies = [[3.0, 0.0, 0.0], [0.0, 2.0, 0.0], [2.0, 1.0, 0.0], [1.0, -4.0, 0.0]]
sines_amplitudes = [0.2, 0.15, 0.08, 0.04]
sines_phases = [0.0, 1.3, -2.1, 0.7]
sines_offset = 0.5
height = "solid"
)";

// The documented bake: h at texel (i, j)'s centre s = ((i, j) + 1/2) / n, the solid texture's
// height at (s, 0) moved into the solid frame.
std::vector<double> cpuBake(const Material& m, uint32_t n) {
    const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(m)));
    const ref::SolidParams params = solidParams(m);
    std::vector<double> out(size_t(n) * n);
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec2 s = (glm::dvec2(i, j) + 0.5) / double(n);
            const glm::dvec3 q(toFrame * glm::dvec4(s, 0.0, 1.0));
            out[size_t(j) * n + i] = m.texture == "sines"
                                         ? ref::sumOfSines(cpuSines(m), q)
                                         : ref::solidHeight(m.texture, q, params).value;
        }
    return out;
}

// float32 noise against double: ~1e-6 per octave for fbm's value (noise_test holds GPU noise to
// 1e-5); the sines' sum of four float sin() of arguments up to 2 pi 5: ~1e-6; marble's sine of a
// phase of ~10 periods: ~1e-5. The image is RGBA32F. Tolerance 1e-4.
TEST_F(ProceduralHeight, BakedImageMatchesCpuAtTexelCentres) {
    struct Case {
        std::string technique, material;
    };
    const Case cases[] = {
        {"relief", kSines},
        {"normal", "texture = \"fbm\"\nsolid_space = \"uv\"\nsolid_frequency = 6.0\n"
                   "solid_seed = 5\nheight = \"solid\"\n"},
        {"pom", "texture = \"marble\"\nsolid_space = \"uv\"\nsolid_frequency = 3.0\n"
                "marble_frequency = 2.0\nheight = \"solid\"\n"},
    };
    for (const Case& c : cases) {
        const Scene scene = planeScene(c.technique, c.material);
        FrameRenderer renderer(ctx(), allocator(), scene);
        uint32_t n = 0;
        const std::vector<double> got = heightImage(renderer, n);
        ASSERT_EQ(n, kProceduralHeightSize);
        const std::vector<double> want = cpuBake(scene.meshes[0].material, n);
        double worst = 0, sum = 0, lo = 1e9, hi = -1e9;
        for (size_t i = 0; i < got.size(); ++i) {
            const double d = std::abs(got[i] - want[i]);
            worst = std::max(worst, d), sum += d;
            lo = std::min(lo, want[i]), hi = std::max(hi, want[i]);
        }
        std::printf("[ measured ] baked %s height %u^2 (%s): GPU vs CPU at texel centres max "
                    "|error| %.2e, mean %.2e (h spans [%.3f, %.3f])\n",
                    scene.meshes[0].material.texture.c_str(), n, c.technique.c_str(), worst,
                    sum / double(got.size()), lo, hi);
        EXPECT_LT(worst, 1e-4) << c.technique;
        EXPECT_GT(hi - lo, 0.2) << c.technique; // a field, not a constant
    }
}

// Texture spectral3d as the height of the normal technique and the parallax family: its volume
// (made at upload by the FFT, passes/procedural/solid_volume.h) is baked over uv as a function
// is, read at level 0 where a function is evaluated (shaders/common/solid_volume.glsl):
// height_space "uv" at (s, 0) for s the texel centres of one tile, "object" at the plane's point
// of each texel's uv (the plane is flat, so the rasterized point is exact:
// P = 2 (u - 1/2, 0, v - 1/2)). The CPU samples the read-back volume (the FFT's halves, which the
// R16F volume holds) trilinearly at the same points. Tolerance: the sampler's weights may be
// 8-bit fixed point (1/256 of a texel step of the volume, whose neighbours differ by ~0.1 at
// beta 2): 2e-3 (lavapipe's are float: measured < 1e-6).
TEST_F(ProceduralHeight, Spectral3dVolumeBakesAsTheHeightOverUv) {
    const double extent = 1.25;
    for (const char* space : {"uv", "object"}) {
        for (const char* technique : {"normal", "relief"}) {
            const bool object = std::string(space) == "object";
            const std::string material =
                std::string("texture = \"spectral3d\"\nsolid_eval = \"baked\"\n"
                            "solid_resolution = 32\nsolid_bake_extent = 1.25\nspectral_beta = 2.0\n"
                            "solid_seed = 4\nheight = \"solid\"\nheight_resolution = 128\n"
                            "height_space = \"") +
                space + "\"\n" + (object ? "" : "solid_space = \"uv\"\n");
            const Scene scene = planeScene(technique, material);
            FrameRenderer renderer(ctx(), allocator(), scene);
            // The technique renders it (before the read-back, which leaves the image for copies).
            RenderRequest request;
            request.readHdr = true;
            const ImageData hdr = renderer.render(request).hdr;
            uint32_t n = 0;
            const std::vector<double> got = heightImage(renderer, n);
            ASSERT_EQ(n, 128u);
            const SpectralField f = spectralFieldOf(scene.meshes[0].material);
            const std::vector<double> volume = synthesizeField(ctx(), allocator(), f);
            const VolumeSampler sampler{volume, int(f.size)};
            double worst = 0, sum = 0, lo = 1e9, hi = -1e9;
            for (uint32_t j = 0; j < n; ++j)
                for (uint32_t i = 0; i < n; ++i) {
                    const glm::dvec2 t = (glm::dvec2(i, j) + 0.5) / double(n);
                    const glm::dvec3 p =
                        object ? 2.0 * glm::dvec3(t.x - 0.5, 0.0, t.y - 0.5) : glm::dvec3(t, 0.0);
                    const double want = sampler.trilinear(p / (2 * extent) + 0.5);
                    const double d = std::abs(got[size_t(j) * n + i] - want);
                    worst = std::max(worst, d), sum += d;
                    lo = std::min(lo, want), hi = std::max(hi, want);
                }
            std::printf("[ measured ] spectral3d 32^3 baked as %s's height over uv (height_space "
                        "%s) %u^2: GPU vs the CPU's trilinear sample of the volume max |error| "
                        "%.2e, mean %.2e (h spans [%.3f, %.3f])\n",
                        technique, space, n, worst, sum / double(n * n), lo, hi);
            EXPECT_LT(worst, 2e-3) << technique << " " << space;
            EXPECT_GT(hi - lo, 0.1) << technique << " " << space; // a field, not a constant
            // The plane's shading varies: the height was read.
            double rlo = 1e9, rhi = -1e9;
            for (uint32_t y = 32; y < 96; ++y)
                for (uint32_t x = 32; x < 96; ++x) {
                    const double v = hdrTexel(hdr, x, y).g;
                    if (v <= 0.0) continue;
                    rlo = std::min(rlo, v), rhi = std::max(rhi, v);
                }
            std::printf("[ measured ]   %s with it: centre radiance spans [%.3f, %.3f]\n",
                        technique, rlo, rhi);
            EXPECT_GT(rhi - rlo, 0.05) << technique << " " << space;
        }
    }
}

// The baked height against the same field as a file: the CPU's bake of the sines written as a
// 512^2 float EXR (read as R32F), given to the same technique with the same colour. The two
// images differ in rounding only (float32 GPU sums against double, and their mip chains: a blit
// chain for the file, a compute box for the bake, which differ where a method reads a level
// above 0), so the renders agree to well under an 8-bit step: mean < 1e-3, 99 % of pixels
// < 4e-3, in every channel of the HDR target (relief's hit view: (s - s0, z); normal: lit).
TEST_F(ProceduralHeight, TechniquesReadTheBakeAsTheSameFieldFromAFile) {
    const Scene baked0 = planeScene("relief", kSines);
    const std::vector<double> field = cpuBake(baked0.meshes[0].material, kProceduralHeightSize);
    ImageData image = ImageData::make(kProceduralHeightSize, kProceduralHeightSize, 1,
                                      PixelType::F32, ColorSpace::Linear);
    for (size_t i = 0; i < field.size(); ++i)
        image.data<float>()[i] = float(field[i]);
    const std::filesystem::path file = testOutputDir() / "procedural_height_sines.exr";
    saveImage(file, image);
    std::string fromFile = kSines;
    fromFile.replace(fromFile.find("height = \"solid\""), 16, "height = \"" + file.string() + "\"");
    struct Case {
        const char* technique;
        const char* extra;
    };
    const Case cases[] = {{"relief", "parallax_view = \"hit\"\n"},
                          {"relief", "parallax_view = \"hit\"\nrelief_accel = \"quadtree\"\n"},
                          {"pom", "parallax_view = \"lit\"\n"},
                          {"normal", "normal_map = \"derived\"\n"}};
    for (const Case& c : cases) {
        const ImageData a =
            renderHdr(ctx(), allocator(), planeScene(c.technique, std::string(kSines) + c.extra));
        const ImageData b =
            renderHdr(ctx(), allocator(), planeScene(c.technique, fromFile + c.extra));
        std::vector<double> diffs;
        size_t covered = 0;
        for (uint32_t y = 0; y < a.height; ++y)
            for (uint32_t x = 0; x < a.width; ++x) {
                const glm::dvec4 pa = hdrTexel(a, x, y), pb = hdrTexel(b, x, y);
                double d = 0;
                for (int k = 0; k < 3; ++k)
                    d = std::max(d, std::abs(pa[k] - pb[k]));
                diffs.push_back(d);
                covered += std::abs(pa.r) + std::abs(pa.g) + std::abs(pa.b) > 0.0;
            }
        std::sort(diffs.begin(), diffs.end());
        double mean = 0;
        for (double d : diffs)
            mean += d / double(diffs.size());
        const double p99 = diffs[diffs.size() * 99 / 100];
        std::string label = c.extra;
        std::replace(label.begin(), label.end(), '\n', ' ');
        std::printf("[ measured ] %s (%s): baked sines height vs the same field as a file: mean "
                    "|difference| %.2e, 99th percentile %.2e, max %.2e (%zu pixels)\n",
                    c.technique, label.c_str(), mean, p99, diffs.back(), covered);
        EXPECT_GT(covered, 5000u) << c.technique;
        EXPECT_LT(mean, 1e-3) << c.technique << " " << c.extra;
        EXPECT_LT(p99, 4e-3) << c.technique << " " << c.extra;
    }
}

// texture = "spectral" with height = "solid": the field is the height image of every height
// technique; the relief's height image (the FFT's level 0) keeps the 1/f^beta spectrum
// (fitted slope within 0.1 of -beta, as fourier_spectral_test holds the colour's), and bump,
// embm-less bump, displacement and normal render it (validation on).
TEST_F(ProceduralHeight, SpectralFieldIsEveryTechniquesHeight) {
    const std::string spectral = "texture = \"spectral\"\nspectral_beta = 3.0\nspectral_size = "
                                 "256\nsolid_seed = 11\nheight = \"solid\"\n";
    {
        FrameRenderer renderer(ctx(), allocator(), planeScene("relief", spectral));
        uint32_t n = 0;
        std::vector<double> field = heightImage(renderer, n);
        ASSERT_EQ(n, 256u);
        double mean = 0;
        for (double v : field)
            mean += v / double(field.size());
        for (double& v : field)
            v -= mean;
        const double slope = ref::logLogSlope(ref::radialPowerSpectrum(field, n), 4, n / 4);
        std::printf("[ measured ] spectral height 256^2, beta 3.0: fitted log-log slope of the "
                    "radially averaged power over f in [4, 64] = %.3f (want -3.0, |error| %.3f)\n",
                    slope, std::abs(slope + 3.0));
        EXPECT_NEAR(slope, -3.0, 0.1);
    }
    for (const char* technique : {"bump", "displacement", "normal", "pom", "relief"}) {
        const ImageData hdr = renderHdr(ctx(), allocator(), planeScene(technique, spectral));
        // The relief shades: the plane's pixels vary (a constant would mean no height was read).
        double lo = 1e9, hi = -1e9;
        for (uint32_t y = 32; y < 96; ++y)
            for (uint32_t x = 32; x < 96; ++x) {
                const double v = hdrTexel(hdr, x, y).g;
                if (v <= 0.0) continue; // the background above the plane
                lo = std::min(lo, v), hi = std::max(hi, v);
            }
        std::printf(
            "[ measured ] %s with the spectral height: centre radiance spans [%.3f, %.3f]\n",
            technique, lo, hi);
        EXPECT_GT(hi - lo, 0.05) << technique;
    }
}

// What a baked height cannot be is one error line naming the key.
TEST_F(ProceduralHeight, BadParametersNameTheKey) {
    auto errorOf = [](const std::string& technique, const std::string& material) -> std::string {
        try {
            Scene scene = loadSceneText(planeText(technique, material), "bad", ".");
            checkTechniques(scene);
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    };
    EXPECT_EQ(errorOf("relief", kSines), "");
    EXPECT_EQ(errorOf("bump", "texture = \"spectral\"\nheight = \"solid\"\n"), "");
    EXPECT_EQ(errorOf("normal", "texture = \"fbm\"\nheight = \"solid\"\nheight_space = "
                                "\"object\"\nheight_resolution = 64\n"),
              "");
    const struct {
        std::string technique, material, want;
    } cases[] = {
        // A texture-space technique needs the texture's slice over uv.
        {"normal", "texture = \"fbm\"\nheight = \"solid\"\n", "material.solid_space must be 'uv'"},
        {"pom",
         "texture = \"wood\"\nsolid_space = \"uv\"\nsolid_eval = \"baked\"\nheight = \"solid\"\n",
         "solid_eval"},
        {"relief", "texture = \"checker\"\nheight = \"solid\"\n", "material.height 'solid'"},
        // A sweep is a colour for the parallax family (at the hit), not a height.
        {"steep", "texture = \"sweep\"\nsolid_space = \"uv\"\nheight = \"solid\"\n",
         "material.height 'solid' is the material's solid texture: material.texture must be"},
        {"relief",
         "texture = \"fbm\"\nsolid_space = \"uv\"\nsolid_octaves = 0\nheight = \"solid\"\n",
         "'mesh.0.material.solid_octaves'"},
        {"relief",
         "texture = \"fbm\"\nsolid_space = \"uv\"\nsolid_octaves = 17\nheight = \"solid\"\n",
         "'mesh.0.material.solid_octaves'"},
        {"pom", "texture = \"spectral\"\nspectral_beta = 5.5\nheight = \"solid\"\n",
         "'mesh.0.material.spectral_beta'"},
        {"pom", "texture = \"spectral\"\nspectral_size = 8192\nheight = \"solid\"\n",
         "'mesh.0.material.spectral_size'"},
        // The baked height's own keys (bakedHeightParams).
        {"relief",
         "texture = \"fbm\"\nsolid_space = \"uv\"\nheight = \"solid\"\nheight_resolution = 8\n",
         "'mesh.0.material.height_resolution'"},
        {"normal",
         "texture = \"fbm\"\nheight = \"solid\"\nheight_resolution = 16385\n",
         "'mesh.0.material.height_resolution'"},
        {"bump", "texture = \"fbm\"\nheight = \"solid\"\nheight_resolution = 256\n",
         "height_resolution"},
        {"pom", "texture = \"spectral\"\nheight = \"solid\"\nheight_space = \"object\"\n",
         "material.height_space does nothing for texture 'spectral'"},
        // Baked over the mesh's uv square once: a turned or scaled s would read past it.
        {"normal",
         "texture = \"fbm\"\nheight = \"solid\"\nheight_space = \"object\"\nuv_rotate = 30.0\n",
         "material.uv_scale must be [1, 1] and uv_rotate 0"},
    };
    for (const auto& c : cases) {
        const std::string e = errorOf(c.technique, c.material);
        std::printf("[ message  ] %s: %s\n", c.technique.c_str(), e.c_str());
        EXPECT_NE(e.find(c.want), std::string::npos) << c.technique << ": " << e;
    }
}

} // namespace
} // namespace texel::test
