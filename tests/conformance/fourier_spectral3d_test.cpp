// Spectral synthesis of a 1/f^beta field in 3D (texture = "spectral3d", passes/procedural/
// spectral_field.h): the inverse 3D FFT's volume read back from lavapipe, its spherically
// averaged power spectrum (a CPU 3D FFT in double, engine/reference/fourier_spectrum.h) follows
// 1/f^beta (the fitted log-log slope within a stated tolerance of -beta, for two betas, as
// fourier_spectral_test holds the 2D field); the texture renders as a baked solid texture on the
// sphere, deterministically; and its bad parameters are one error line naming the key.
#include "engine/core/error.h"
#include "engine/io/color.h"
#include "engine/reference/fourier_spectrum.h"
#include "engine/render/upload.h"
#include "passes/procedural/spectral_field.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/solid_bump_normals.h"
#include "tests/conformance/spectral_readback.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/scene_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace texel::test {
namespace {

class FourierSpectral3d : public GpuTest {};

// A shell of radius r holds ~4 pi r^2 modes (a 2D ring ~2 pi r), each of power |F|^2 (1 + cos
// theta) / 2 with a random theta: the shells' means scatter by ~1/(sqrt(2 pi) r), and the fit
// over r in [4, 16] of 64^3 is good to a few hundredths. Tolerance 0.1, as in 2D.
TEST_F(FourierSpectral3d, PowerSpectrumFollowsOneOverFToTheBeta) {
    for (double beta : {2.0, 3.0}) {
        const SpectralField f{64, beta, 7, 3};
        std::vector<double> field = synthesizeField(ctx(), allocator(), f);
        double mean = 0, lo = 1, hi = 0;
        for (double v : field)
            mean += v / double(field.size()), lo = std::min(lo, v), hi = std::max(hi, v);
        for (double& v : field)
            v -= mean;
        const std::vector<double> power = ref::radialPowerSpectrum3d(field, f.size);
        const double slope = ref::logLogSlope(power, 4, f.size / 4);
        std::printf("[ measured ] spectral volume 64^3, beta %.1f: fitted log-log slope of the "
                    "spherically averaged power over f in [4, 16] = %.3f (want %.1f, |error| "
                    "%.3f; the field spans [%.3f, %.3f])\n",
                    beta, slope, -beta, std::abs(slope + beta), lo, hi);
        EXPECT_NEAR(slope, -beta, 0.1) << "beta " << beta;
        EXPECT_GT(hi - lo, 0.3); // a field, not a constant
    }
}

std::string sphereScene(const std::string& material) {
    return R"([camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
shape = "sphere"
[mesh.material]
texture = "spectral3d"
ambient = 1.0
specular = 0.0
)" + material +
           "\n" + blackOutput(64, 64);
}

// As a solid texture: the sphere's pixels are the volume's grey, varying over the surface; one
// seed renders byte-identical twice, another seed differently.
TEST_F(FourierSpectral3d, SolidTextureRendersDeterministically) {
    auto render = [&](int seed) {
        return renderHdr(ctx(), allocator(),
                         checkedSceneFromText(sphereScene("solid_eval = \"baked\"\n"
                                                          "solid_resolution = 32\n"
                                                          "spectral_beta = 2.5\nsolid_seed = " +
                                                          std::to_string(seed) + "\n"),
                                              "spectral3d"));
    };
    const ImageData a = render(3), b = render(3), c = render(4);
    double lo = 1e9, hi = -1e9;
    for (uint32_t y = 20; y < 44; ++y)
        for (uint32_t x = 20; x < 44; ++x) {
            const glm::dvec4 p = hdrTexel(a, x, y);
            EXPECT_NEAR(p.r, p.g, 1e-3); // grey
            lo = std::min(lo, p.r), hi = std::max(hi, p.r);
        }
    std::printf("[ measured ] spectral3d 32^3 on the sphere: centre grey spans [%.3f, %.3f]\n", lo,
                hi);
    EXPECT_GT(hi - lo, 0.1);
    EXPECT_EQ(a.bytes, b.bytes);
    EXPECT_NE(a.bytes, c.bytes);
}

// The render against a CPU reference: a cube turned to show three faces, flat-lit (ambient 1,
// no lights, so a pixel's radiance is the texture's value), texture spectral3d baked 16^3 over
// the object-space cube of solid_bake_extent 1.25. For each pixel the CPU casts the ray through
// its centre, finds the cube's object-space point and samples the volume's CPU twin there (the
// same synthesis read back: its level 0; trilinear at s = p / (2 e) + 1/2, texel centres at
// (i + 1/2) / n). The faces are magnified (a texel spans > 2 pixels where the face's normal is
// within 72 degrees of the view), so the sampler reads level 0. Pixels within 0.03 of a face's
// edge are left out (the rasterizer's coverage there is the edge's). Tolerance: the HDR target
// is RGBA16F (2^-11 relative) and the sampler's weights may be 8-bit fixed point (1/256 of a
// texel step, ~1e-3 here): max 4e-3, mean 5e-4.
TEST_F(FourierSpectral3d, RenderSamplesTheVolumeAtTheObjectPoint) {
    const double extent = 1.25;
    const Scene scene = checkedSceneFromText(R"([camera]
position = [0.0, 0.0, 3.6]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
shape = "cube"
rotate = [30.0, 40.0, 0.0]
[mesh.material]
texture = "spectral3d"
ambient = 1.0
specular = 0.0
solid_eval = "baked"
solid_resolution = 16
solid_bake_extent = 1.25
spectral_beta = 2.0
solid_seed = 9
)" + blackOutput(128, 128),
                                             "spectral3d");
    const SpectralField f = spectralFieldOf(scene.meshes[0].material);
    const std::vector<double> volume = synthesizeField(ctx(), allocator(), f);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const VolumeSampler sampler{volume, int(f.size)};
    auto trilinear = [&](glm::dvec3 s) { return sampler.trilinear(s); };
    // The camera's rays into object space.
    const glm::dmat4 toObject = glm::inverse(glm::dmat4(scene.meshes[0].transform()));
    double worst = 0, sum = 0;
    size_t count = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x) {
            const Ray ray = pixelRay(scene.camera, hdr.width, hdr.height, x, y);
            const glm::dvec3 o(toObject * glm::dvec4(glm::dvec3(ray.origin), 1.0));
            const glm::dvec3 d(toObject * glm::dvec4(glm::dvec3(ray.direction), 0.0));
            // The nearest face of [-1, 1]^3 the ray enters (slabs).
            double tNear = -1e30, tFar = 1e30;
            int axis = -1;
            for (int a = 0; a < 3; ++a) {
                const double t0 = (-1 - o[a]) / d[a], t1 = (1 - o[a]) / d[a];
                const double lo = std::min(t0, t1), hi = std::max(t0, t1);
                if (lo > tNear) tNear = lo, axis = a;
                tFar = std::min(tFar, hi);
            }
            if (tNear > tFar || tNear <= 0) continue;
            const glm::dvec3 p = o + tNear * d;
            bool nearEdge = false;
            for (int a = 0; a < 3; ++a)
                nearEdge |= a != axis && std::abs(p[a]) > 0.97;
            const double facing = std::abs(glm::normalize(d)[axis]);
            if (nearEdge || facing < 0.3) continue;
            const double want = trilinear(p / (2 * extent) + 0.5);
            const glm::dvec4 got = hdrTexel(hdr, x, y);
            const double e = std::abs(got.r - want);
            worst = std::max(worst, e), sum += e, ++count;
        }
    std::printf("[ measured ] spectral3d 16^3 on a turned cube, 128^2: render vs the CPU's "
                "trilinear sample of the volume at each pixel's object point: max |error| %.2e, "
                "mean %.2e over %zu pixels\n",
                worst, sum / double(std::max<size_t>(count, 1)), count);
    EXPECT_GT(count, 4000u);
    EXPECT_LT(worst, 4e-3);
    EXPECT_LT(sum / double(std::max<size_t>(count, 1)), 5e-4);
}

// spectral3d as a bump height (height = "solid"): the volume has no formula to differentiate,
// so the material module takes h as its trilinear value at the object point and dh/dp by central
// differences one texel apart (surface_material.glsl, materialBakedHeight; level 0 here:
// solid_mips = false). The CPU takes the same differences of the read-back volume's trilinear
// twin at the rasterized point and applies the lecture's N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)
// with central differences of the sphere (solid_bump_normals.h). Tolerance: the sampler's
// weights may be 8-bit fixed point (1/256 of a texel step in h, ~1e-4 in a difference of two
// texels), the RGBA16F target rounds the normal to 2^-11: measured below.
TEST_F(FourierSpectral3d, SolidHeightIsTheVolumesCentralDifferences) {
    const double extent = 1.25;
    const Scene scene = checkedSceneFromText(R"([camera]
position = [0.6, 1.2, 3.6]
target = [0.0, 0.0, 0.0]
fov = 40
[[mesh]]
shape = "sphere"
[mesh.material]
technique = "bump"
texture = "spectral3d"
height = "solid"
height_scale = 0.05
bump_view = "normals"
solid_eval = "baked"
solid_resolution = 32
solid_bake_extent = 1.25
solid_mips = false
spectral_beta = 3.0
solid_seed = 9
)" + blackOutput(128, 128),
                                             "spectral3d-bump");
    const SpectralField f = spectralFieldOf(scene.meshes[0].material);
    const std::vector<double> volume = synthesizeField(ctx(), allocator(), f);
    const VolumeSampler sampler{volume, int(f.size)};
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const double lo = 0.5 / f.size, hi = 1.0 - 0.5 / f.size, d = 1.0 / f.size;
    auto sOf = [&](glm::dvec3 p) { return p / (2 * extent) + 0.5; };
    auto value = [&](glm::dvec3 p) { return sampler.trilinear(glm::clamp(sOf(p), lo, hi)); };
    auto gradient = [&](glm::dvec3 p) {
        glm::dvec3 g;
        for (int i = 0; i < 3; ++i) {
            glm::dvec3 o(0.0);
            o[i] = d;
            g[i] = (sampler.trilinear(glm::clamp(sOf(p) + o, lo, hi)) -
                    sampler.trilinear(glm::clamp(sOf(p) - o, lo, hi))) /
                   (2 * d) / (2 * extent);
        }
        return g;
    };
    const SolidBumpErrors e = solidBumpErrors(scene, hdr, 128, glm::dvec3(1.0), value, gradient);
    std::printf("[ measured ] spectral3d 32^3 as a bump height on the sphere: GPU normal vs the "
                "lecture's N~ from the CPU's central differences of the volume, %llu pixels: max "
                "%.3f deg, mean %.4f deg (%llu over 0.25 deg); vs the flipped perturbation mean "
                "%.2f deg; mean bump tilt %.2f deg\n",
                (unsigned long long)e.lecture.pixels, e.lecture.max, e.lecture.mean(),
                (unsigned long long)e.over, e.flipped.mean(), e.tilt.mean());
    EXPECT_GT(e.lecture.pixels, 4000u);
    EXPECT_LT(e.lecture.max, 0.25);
    EXPECT_LT(e.lecture.mean(), 0.05);
    EXPECT_GT(e.tilt.mean(), 1.0);                    // the volume bumps visibly
    EXPECT_GT(e.flipped.mean(), 1.5 * e.tilt.mean()); // with the lecture's sign
}

// Every height technique takes the volume as its height (height = "solid"): a sphere lit by a
// shadow-casting directional light, so displacement's shadow caster reads the volume where it makes
// its vertices too (binding 5 in every stage that displaces); validation on. The sphere's shading
// varies (a constant would mean no height was read), and displacement moves the silhouette
// (its coverage differs from bump's on the same volume). The values themselves are held by
// Displacement.SolidVolumeHeightVerticesArePPlusTheVolumeAtTheObjectPoint and
// ProceduralHeight.Spectral3dVolumeBakesAsTheHeightOverUv.
TEST_F(FourierSpectral3d, VolumeIsEveryHeightTechniquesHeight) {
    auto render = [&](const std::string& technique) {
        const bool overUv = technique != "bump" && technique != "displacement";
        Scene scene = checkedSceneFromText(std::string(R"([camera]
position = [0.0, 0.4, 3.2]
target = [0.0, 0.0, 0.0]
fov = 45
[[light]]
type = "directional"
direction = [-0.45, -0.9, -0.75]
shadow = true
[[mesh]]
shape = "sphere"
[mesh.material]
technique = ")") + technique + R"("
texture = "spectral3d"
solid_eval = "baked"
solid_resolution = 32
solid_bake_extent = 1.25
spectral_beta = 2.5
solid_seed = 9
height = "solid"
height_scale = 0.15
height_bias = -0.5
)" + (overUv ? "height_space = \"object\"\nheight_resolution = 256\n" : "") +
                                               R"([output]
width = 96
height = 96
background = [0.0, 0.0, 0.0]
)",
                                           "spectral3d-heights");
        return renderHdr(ctx(), allocator(), scene);
    };
    size_t bumpCovered = 0;
    for (const char* technique : {"bump", "displacement", "normal", "pom", "relief"}) {
        const ImageData hdr = render(technique);
        double lo = 1e9, hi = -1e9;
        size_t covered = 0;
        for (uint32_t y = 0; y < hdr.height; ++y)
            for (uint32_t x = 0; x < hdr.width; ++x) {
                const glm::dvec4 p = hdrTexel(hdr, x, y);
                if (p.r + p.g + p.b <= 0.0) continue;
                ++covered;
                if (x >= 32 && x < 64 && y >= 32 && y < 64)
                    lo = std::min(lo, p.g), hi = std::max(hi, p.g);
            }
        if (std::string(technique) == "bump") bumpCovered = covered;
        std::printf("[ measured ] %s with the spectral3d height: centre radiance spans [%.3f, "
                    "%.3f], %zu pixels covered\n",
                    technique, lo, hi, covered);
        EXPECT_GT(hi - lo, 0.05) << technique;
        if (std::string(technique) == "displacement")
            EXPECT_NE(covered, bumpCovered) << "the displaced silhouette should move";
    }
}

TEST_F(FourierSpectral3d, BadParametersNameTheKey) {
    auto errorOf = [](const std::string& material) -> std::string {
        try {
            checkedSceneFromText(sphereScene(material), "spectral3d");
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    };
    EXPECT_EQ(errorOf("solid_eval = \"baked\"\n"), "");
    // A bump height (SolidHeightIsTheVolumesCentralDifferences), and every other technique's.
    for (const char* technique : {"bump", "embm", "displacement"})
        EXPECT_EQ(
            errorOf(std::string("solid_eval = \"baked\"\nheight = \"solid\"\ntechnique = \"") +
                    technique + "\"\n"),
            "")
            << technique;
    for (const char* technique : {"normal", "pom", "relief"})
        EXPECT_EQ(errorOf(std::string("solid_eval = \"baked\"\nheight = \"solid\"\nsolid_space = "
                                      "\"uv\"\ntechnique = \"") +
                          technique + "\"\n"),
                  "")
            << technique;
    const struct {
        const char* material;
        const char* want;
    } cases[] = {
        {"", "'mesh.0.material.solid_eval' must be 'baked'"},
        {"solid_eval = \"baked\"\nsolid_resolution = 48\n",
         "'mesh.0.material.solid_resolution' must be a power of two"},
        {"solid_eval = \"baked\"\nsolid_resolution = 512\n", "'mesh.0.material.solid_resolution'"},
        {"solid_eval = \"baked\"\nspectral_beta = 5.5\n", "'mesh.0.material.spectral_beta'"},
        {"solid_eval = \"baked\"\nspectral_size = 64\n",
         "'mesh.0.material.spectral_size' does nothing here"},
        {"solid_eval = \"baked\"\nsolid_octaves = 3\n",
         "'mesh.0.material.solid_octaves' does nothing here"},
        // Every height technique takes the volume (SolidHeightDisplacesByTheVolume, ...), at the
        // object point where it reads the height there.
        {"solid_eval = \"baked\"\nheight = \"solid\"\ntechnique = \"displacement\"\n"
         "solid_space = \"uv\"\n",
         "material.height 'solid' with texture 'spectral3d' needs solid_space 'object'"},
    };
    for (const auto& c : cases) {
        const std::string e = errorOf(c.material);
        std::printf("[ message  ] %s\n", e.c_str());
        EXPECT_NE(e.find(c.want), std::string::npos) << c.material << " -> " << e;
    }
}

} // namespace
} // namespace texel::test
