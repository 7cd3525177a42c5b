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
#include "engine/scene/scene_loader.h"
#include "passes/procedural/spectral_field.h"
#include "passes/technique.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/spectral_readback.h"
#include "tests/harness/gpu_test.h"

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
           R"(
[output]
width = 64
height = 64
background = [0.0, 0.0, 0.0]
)";
}

// As a solid texture: the sphere's pixels are the volume's grey, varying over the surface; one
// seed renders byte-identical twice, another seed differently.
TEST_F(FourierSpectral3d, SolidTextureRendersDeterministically) {
    auto render = [&](int seed) {
        Scene scene = loadSceneText(sphereScene("solid_eval = \"baked\"\nsolid_resolution = "
                                                "32\nspectral_beta = 2.5\nsolid_seed = " +
                                                std::to_string(seed) + "\n"),
                                    "spectral3d", testOutputDir());
        checkTechniques(scene);
        return renderHdr(ctx(), allocator(), scene);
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

TEST_F(FourierSpectral3d, BadParametersNameTheKey) {
    auto errorOf = [](const std::string& material) -> std::string {
        try {
            Scene scene = loadSceneText(sphereScene(material), "spectral3d", ".");
            checkTechniques(scene);
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    };
    EXPECT_EQ(errorOf("solid_eval = \"baked\"\n"), "");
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
        {"solid_eval = \"baked\"\nheight = \"solid\"\ntechnique = \"bump\"\n", "material.height"},
    };
    for (const auto& c : cases) {
        const std::string e = errorOf(c.material);
        std::printf("[ message  ] %s\n", e.c_str());
        EXPECT_NE(e.find(c.want), std::string::npos) << c.material << " -> " << e;
    }
}

} // namespace
} // namespace texel::test
