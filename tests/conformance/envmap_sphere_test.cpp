// The mirror sphere against a CPU reference: each pixel's view ray reflected off the analytic
// unit sphere, the lat-long image sampled bilinearly at the exact reflected direction (turned by
// the environment's rotation, times its intensity). GPU vs CPU RMSE is printed and bounded for
// the cube, lat-long and sphere-map lookups; for the sphere map also by distance from the map's
// centre (its texels cover more solid angle towards the rim, which looks up -z).
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/envmap_sphere_scene.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <random>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kRotation = 30, kIntensity = 1.5f;

double sphereMapRadius(glm::vec3 r) {
    // Miller and Hoffman's ball seen from +z: radius |r.xy| / sqrt(2 (1 + r.z))
    // (docs/environment.md)
    return std::sqrt(double(r.x * r.x + r.y * r.y) / std::max(2.0 * (1.0 + r.z), 1e-12));
}

class EnvmapSphere : public GpuTest {};

TEST_F(EnvmapSphere, MirrorSphereMatchesReflectedLatLongLookup) {
    const std::filesystem::path dir = testOutputDir() / "envmap_sphere";
    std::filesystem::create_directories(dir);
    const ImageData latLong = syntheticLatLong(512, 256);
    saveImage(dir / "synthetic.exr", latLong);
    const glm::mat3 turn =
        glm::mat3(glm::rotate(glm::mat4(1), glm::radians(-kRotation), {0, 1, 0}));

    for (const char* lookup : {"cube", "latlong", "spheremap"}) {
        const std::string text =
            envSphereScene({dir / "synthetic.exr", kRotation, kIntensity, false,
                            "env_lookup = \"" + std::string(lookup) + "\""});
        const Scene scene = loadSceneText(text, "envmap_sphere", dir);
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        double sum = 0, bins[4] = {}, worst = 0;
        uint64_t n = 0, binCount[4] = {};
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
                const auto hit = reflectOffUnitSphere(ray.origin, ray.direction);
                // Off the silhouette: there the 64 x 32 mesh's interpolated normals and the
                // reflection's fast change dominate the difference.
                if (!hit || hit->cosView < 0.3f) continue;
                const glm::vec3 want =
                    kIntensity * sampleLatLong(latLong, latLongUV(turn * hit->reflected));
                const glm::dvec4 got = hdrTexel(hdr, x, y);
                const double e2 = (std::pow(got.r - want.r, 2) + std::pow(got.g - want.g, 2) +
                                   std::pow(got.b - want.b, 2)) /
                                  3;
                sum += e2;
                worst = std::max(worst, std::sqrt(e2));
                ++n;
                const int bin = std::min(3, int(sphereMapRadius(turn * hit->reflected) * 4));
                bins[bin] += e2;
                ++binCount[bin];
            }
        const double rmse = std::sqrt(sum / double(n));
        std::printf("[ measured ] mirror sphere, %s lookup: RMSE %.5f over %llu pixels (worst "
                    "pixel %.4f; radiance 0.1..1.35)\n",
                    lookup, rmse, (unsigned long long)n, worst);
        if (std::string(lookup) == "spheremap")
            for (int b = 0; b < 4; ++b)
                if (binCount[b])
                    std::printf("[ measured ]   sphere-map radius %.2f-%.2f: RMSE %.5f over %llu "
                                "pixels\n",
                                b * 0.25, (b + 1) * 0.25, std::sqrt(bins[b] / double(binCount[b])),
                                (unsigned long long)binCount[b]);
        EXPECT_GT(n, 4000u);
        // Bounds: the GPU's paths resample the map (lat-long -> cube -> screen, or -> sphere
        // map), filter with mips over each pixel's footprint and store RGBA16F; the reference
        // samples level 0 at the pixel centre's exact direction.
        EXPECT_LT(rmse, std::string(lookup) == "spheremap" ? 0.02 : 0.01) << lookup;
        if (rmse >= 0.01) saveImage(dir / (std::string(lookup) + "_render.exr"), hdr);
    }
}

// fresnel = "schlick" and env_mix over the lit base: with no lights and ambient 1 the lit base is
// the material colour c, so each pixel is mix(c, env(R), env_mix F), F = f0 + (1 - f0)(1 - N.V)^5
// at the analytic sphere's normal.
TEST_F(EnvmapSphere, SchlickFresnelOverTheLitBase) {
    const std::filesystem::path dir = testOutputDir() / "envmap_sphere";
    std::filesystem::create_directories(dir);
    const ImageData latLong = syntheticLatLong(512, 256);
    saveImage(dir / "synthetic.exr", latLong);
    const glm::vec3 base(0.2f, 0.3f, 0.8f);
    constexpr float kF0 = 0.1f, kMix = 0.8f;
    char material[256];
    std::snprintf(material, sizeof material,
                  "texture = \"white\"\ncolor = [%g, %g, %g]\nambient = 1\nspecular = 0\n"
                  "fresnel = \"schlick\"\nf0 = %g\nenv_mix = %g",
                  base.r, base.g, base.b, kF0, kMix);
    const std::string text = envSphereScene({dir / "synthetic.exr", 0, 1, false, material});
    const Scene scene = loadSceneText(text, "envmap_fresnel", dir);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    double sum = 0, rim = 0;
    uint64_t n = 0, rimCount = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
            const auto hit = reflectOffUnitSphere(ray.origin, ray.direction);
            if (!hit || hit->cosView < 0.2f) continue;
            const float f = kF0 + (1 - kF0) * std::pow(1 - hit->cosView, 5.0f);
            const glm::vec3 want =
                glm::mix(base, sampleLatLong(latLong, latLongUV(hit->reflected)), kMix * f);
            const glm::dvec4 got = hdrTexel(hdr, x, y);
            const double e2 = (std::pow(got.r - want.r, 2) + std::pow(got.g - want.g, 2) +
                               std::pow(got.b - want.b, 2)) /
                              3;
            sum += e2;
            ++n;
            if (hit->cosView < 0.5f) rim += e2, ++rimCount;
        }
    const double rmse = std::sqrt(sum / double(n));
    std::printf("[ measured ] Schlick sphere (f0 %g, env_mix %g): RMSE %.5f over %llu pixels, "
                "%.5f over the %llu where N.V < 0.5\n",
                kF0, kMix, rmse, (unsigned long long)n, std::sqrt(rim / double(rimCount)),
                (unsigned long long)rimCount);
    EXPECT_GT(n, 4000u);
    EXPECT_LT(rmse, 0.005); // the interpolated mesh normal against the analytic one, RGBA16F
}

// The GGX lobe's prefiltered radiance about r by plain Monte Carlo (independent random half
// vectors, not the GPU's Hammersley set, and the exact lat-long lookup at each direction, not
// a mip): the split-sum definition docs/scene.md states, N = V = r,
//   sum env(L) (N.L) / sum (N.L),  H ~ D_GGX(H) (N.H),  alpha = roughness^2.
glm::vec3 lobeIntegral(const ImageData& latLong, glm::vec3 n, float roughness, std::mt19937& rng,
                       int samples) {
    std::uniform_real_distribution<float> u(0, 1);
    const float a2 = std::pow(roughness, 4.0f);
    const glm::vec3 up = std::abs(n.y) < 0.999f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 t = glm::normalize(glm::cross(up, n)), b = glm::cross(n, t);
    glm::vec3 sum(0);
    float weight = 0;
    for (int i = 0; i < samples; ++i) {
        const float phi = 2 * kPi * u(rng), x = u(rng);
        const float cosT = std::sqrt((1 - x) / (1 + (a2 - 1) * x));
        const float sinT = std::sqrt(std::max(0.0f, 1 - cosT * cosT));
        const glm::vec3 h = sinT * std::cos(phi) * t + sinT * std::sin(phi) * b + cosT * n;
        const glm::vec3 l = 2 * glm::dot(n, h) * h - n;
        const float nl = glm::dot(n, l);
        if (nl <= 0) continue;
        sum += sampleLatLong(latLong, latLongUV(l)) * nl;
        weight += nl;
    }
    return sum / weight;
}

TEST_F(EnvmapSphere, RoughSphereMatchesMonteCarloLobe) {
    const std::filesystem::path dir = testOutputDir() / "envmap_sphere";
    std::filesystem::create_directories(dir);
    const ImageData latLong = syntheticLatLong(512, 256);
    saveImage(dir / "synthetic.exr", latLong);
    std::mt19937 rng(19);
    for (const float roughness : {0.4f, 0.5f, 1.0f}) {
        const std::string text = envSphereScene(
            {dir / "synthetic.exr", 0, 1, false, "roughness = " + std::to_string(roughness)});
        const Scene scene = loadSceneText(text, "envmap_rough", dir);
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        double sum = 0, worst = 0;
        uint64_t n = 0;
        for (uint32_t y = 2; y < kSize; y += 5)
            for (uint32_t x = 2; x < kSize; x += 5) {
                const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
                const auto hit = reflectOffUnitSphere(ray.origin, ray.direction);
                if (!hit || hit->cosView < 0.3f) continue;
                const glm::vec3 want = lobeIntegral(latLong, hit->reflected, roughness, rng, 4096);
                const glm::dvec4 got = hdrTexel(hdr, x, y);
                const double e2 = (std::pow(got.r - want.r, 2) + std::pow(got.g - want.g, 2) +
                                   std::pow(got.b - want.b, 2)) /
                                  3;
                sum += e2;
                worst = std::max(worst, std::sqrt(e2));
                ++n;
            }
        const double rmse = std::sqrt(sum / double(n));
        std::printf("[ measured ] rough sphere, roughness %g: RMSE %.5f against a 4096-sample "
                    "Monte Carlo lobe over %llu pixels (worst %.4f)\n",
                    roughness, rmse, (unsigned long long)n, worst);
        EXPECT_GT(n, 250u);
        // 128 filtered importance samples a texel, a level's texels (64^2 faces at level 0 down
        // to 8^2 at roughness 1: levels 0, 1/3, 2/3, 1 for this small cube, so 0.4 and 0.5 are
        // both read between two lobes) and the reference's own noise (4096 samples).
        EXPECT_LT(rmse, 0.01) << roughness;
    }
}

} // namespace
} // namespace texel::test
