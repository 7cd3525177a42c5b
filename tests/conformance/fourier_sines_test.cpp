// Gardner's sum of sinusoids (texture = "sines", engine/scene/solid_texture.h) through the
// material module on lavapipe against its CPU evaluation (engine/reference/fourier_sines.h, in
// double): as a solid texture at the object point (sphere), as a 2D texture at the uv (cube,
// solid_space = "uv"), and as a procedural bump height (bump's height = "solid") whose normal is
// compared with the lecture's N~ from central differences of the CPU sum.
#include "engine/mesh/shapes.h"
#include "engine/reference/fourier_sines.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/solid_texture.h"
#include "passes/technique.h"
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/solid_reference_params.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/conformance/plane_normals.h"
#include "tests/conformance/solid_bump_normals.h"
#include "tests/conformance/solid_frame_scene.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class FourierSines : public GpuTest {};

constexpr uint32_t kSize = 128;

// Five terms with 3D frequencies, amplitudes summing to 0.45 around 0.5 (t stays in [0.05,
// 0.95]), through a moved, turned and scaled solid frame; lit by ambient 1 alone (radiance =
// albedo) unless `extra` says otherwise.
Scene sinesScene(const std::string& shape, const std::string& technique,
                 const std::string& extra = "") {
    return solidFrameScene(shape, "technique = \"" + technique + R"("
texture = "sines"
sines_frequencies = [[3.0, 0.0, 0.0], [0.0, 2.5, 1.0], [1.5, -2.0, 0.5], [5.0, 4.0, -3.0], [0.5, 0.0, 7.0]]
sines_amplitudes = [0.15, 0.12, 0.08, 0.05, -0.05]
sines_phases = [0.0, 1.3, -2.1, 0.7, 4.0]
sines_offset = 0.5
)" + extra,
                           "fourier-sines", kSize);
}

// Every interior pixel's HDR radiance (grey t) against t at the ray-cast hit: the object point
// or (u, v, 0), moved into the solid frame.
ErrorStats compareWithCpu(const ImageData& hdr, const Scene& scene, bool atUv) {
    const MeshInstance& instance = scene.meshes.at(0);
    const std::vector<Hit> hits = MeshRaycaster(makeShape(instance.shape), instance.transform())
                                      .castImage(scene.camera, kSize, kSize);
    const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(instance.material)));
    const ref::SumOfSines sines = cpuSines(instance.material);
    ErrorStats e;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            if (!interiorPixel(hits, kSize, kSize, x, y)) continue;
            const Hit& hit = hits[y * kSize + x];
            const glm::dvec3 p = atUv ? glm::dvec3(hit.uv, 0.0) : hit.position;
            const double want = ref::sumOfSines(sines, glm::dvec3(toFrame * glm::dvec4(p, 1.0)));
            const glm::dvec4 got = hdrTexel(hdr, x, y);
            double d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(got[c] - want));
            e.add(d);
        }
    return e;
}

// The RGBA16F target rounds t in [0.05, 0.95] to 2^-11 relative (<= 4.7e-4); the rasterized
// object point differs from the ray cast's by ~1e-6, times a gradient of at most
// 2 pi sum |a_i| |f_i| ~ 8 per unit: well under that. Tolerance 1e-3.
TEST_F(FourierSines, SolidOnTheSphereMatchesCpuSum) {
    const Scene scene = sinesScene("sphere", "forward");
    const ErrorStats e = compareWithCpu(renderHdr(ctx(), allocator(), scene), scene, false);
    std::printf("[ measured ] sines at the object point (sphere): GPU vs CPU sum over %llu pixels: "
                "max |error| %.2e, mean %.2e\n",
                (unsigned long long)e.pixels, e.max, e.mean());
    EXPECT_GT(e.pixels, 5000u);
    EXPECT_LT(e.max, 1e-3);
}

TEST_F(FourierSines, TwoDimensionalAtUvOnTheCubeMatchesCpuSum) {
    const Scene scene = sinesScene("cube", "forward", "solid_space = \"uv\"\n");
    const ErrorStats e = compareWithCpu(renderHdr(ctx(), allocator(), scene), scene, true);
    std::printf("[ measured ] sines at (u, v, 0) (cube): GPU vs CPU sum over %llu pixels: "
                "max |error| %.2e, mean %.2e\n",
                (unsigned long long)e.pixels, e.max, e.mean());
    EXPECT_GT(e.pixels, 5000u);
    EXPECT_LT(e.max, 1e-3);
}

// solid_eval = "baked": the sum evaluated once per texel of a one-channel volume over [-1, 1]^3
// (bake_solid.comp.glsl, the fragment shaders' own sinesTexture) and sampled trilinearly, against
// the CPU sum at the ray-cast point as above. Level 0 alone (solid_mips = false) shows the bake's
// own error, trilinear interpolation of texel-centre samples: ~h^2 |t''| / 8 with h = 2 / n and
// |t''| <= sum (2 pi |f_i|)^2 |a_i| ~ 300 here, so ~4x less each doubling of solid_resolution;
// the default mip chain adds the filtering where a pixel covers more than a texel (the analytic
// texture point-samples, so neither is the other's truth there).
TEST_F(FourierSines, BakedVolumeErrorFallsWithResolution) {
    std::printf("[ measured ] sines on the sphere, baked vs the CPU sum (linear radiance):\n");
    double previous = 1e9;
    for (int n : {32, 64, 128, 256}) {
        const Scene scene = sinesScene(
            "sphere", "forward",
            "solid_eval = \"baked\"\nsolid_mips = false\nsolid_resolution = " + std::to_string(n) +
                "\n");
        const ErrorStats e = compareWithCpu(renderHdr(ctx(), allocator(), scene), scene, false);
        std::printf("[ measured ]   %3d^3, level 0: max |error| %.2e, mean %.2e over %llu pixels\n",
                    n, e.max, e.mean(), (unsigned long long)e.pixels);
        EXPECT_GT(e.pixels, 5000u);
        EXPECT_LT(e.mean(), previous) << n;
        previous = e.mean();
    }
    // Measured means 2.5e-2, 7.1e-3, 1.9e-3, 6.2e-4 (3.5-3.8x a doubling); max at 256^3 3.3e-3.
    EXPECT_LT(previous, 1e-3);
    const Scene chain =
        sinesScene("sphere", "forward", "solid_eval = \"baked\"\nsolid_resolution = 128\n");
    const ErrorStats e = compareWithCpu(renderHdr(ctx(), allocator(), chain), chain, false);
    std::printf("[ measured ]   128^3 with its mip chain: max |error| %.2e, mean %.2e\n", e.max,
                e.mean());
    EXPECT_LT(e.mean(), 8e-3); // measured 5.7e-3: the chain filters where pixels minify
}

// As a height: bump's height = "solid" takes F = height_scale t(P) with the exact gradient the
// shader sums; the reference differentiates the CPU sum by central differences over the
// sphere's uv and applies the lecture's N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)
// (bump_reference.h), at the rasterized (chordal) point as solid_texture_test does.
TEST_F(FourierSines, BumpHeightNormalsMatchLectureFormula) {
    const glm::dvec3 scale(1.0);
    Scene scene = sinesScene("sphere", "bump",
                             "height = \"solid\"\nheight_scale = 0.02\nbump_view = \"normals\"\n");
    scene.meshes[0].rotate = glm::vec3(0.0f);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const ref::SumOfSines sines = cpuSines(scene.meshes[0].material);
    const SolidBumpErrors e = solidBumpErrors(
        scene, hdr, kSize, scale, [&](glm::dvec3 q) { return ref::sumOfSines(sines, q); });
    const ErrorStats &lecture = e.lecture, &tilt = e.tilt;
    std::printf("[ measured ] sines as a bump height (sphere): GPU normal vs the lecture's N~ "
                "from central differences of the CPU sum, %llu pixels: max %.3f deg, mean %.4f "
                "deg; mean bump tilt %.2f deg\n",
                (unsigned long long)lecture.pixels, lecture.max, lecture.mean(), tilt.mean());
    EXPECT_GT(lecture.pixels, 4000u);
    EXPECT_LT(lecture.max, 0.25); // the RGBA16F target's rounding, as for the noise bump
    EXPECT_LT(lecture.mean(), 0.1);
    EXPECT_GT(tilt.mean(), 2.0); // the sinusoids tilt the normal visibly
}

} // namespace
} // namespace texel::test
