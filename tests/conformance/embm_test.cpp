// technique = "embm" (environment map + bump map) against a CPU reflection off the exact
// perturbed normal: each pixel's camera ray (camera_rays.h) meets the analytic plane or sphere,
// the lecture's N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N) comes from bump_reference.h (the
// documented h and P, every derivative a central difference in double precision, not the
// shader's analytic derivatives), the ray is reflected about it, and the lat-long image is
// sampled bilinearly at the exact reflected direction (envmap_reference.h; turned by the
// environment's rotation, times its intensity). GPU vs CPU RMSE is printed and bounded for the
// cube and lat-long lookups, on the plane, the sphere and (through the mesh tangent frame) the
// cube's top face; the same render against the reflection off the unperturbed normal
// and off the wrong-sign perturbation must NOT match, so the bound can only pass with the bump.
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/plane_normals.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kRotation = 30, kIntensity = 1.5f;

class Embm : public GpuTest {};

// Errors of one render against three CPU references (RGB RMSE over the compared pixels).
struct ReflectionErrors {
    double sum = 0, sumFlat = 0, sumFlipped = 0;
    uint64_t n = 0;
    double rmse() const { return std::sqrt(sum / double(n)); }
    double rmseFlat() const { return std::sqrt(sumFlat / double(n)); }
    double rmseFlipped() const { return std::sqrt(sumFlipped / double(n)); }
};

double squaredError(glm::dvec3 got, glm::vec3 want) {
    const glm::dvec3 d = got - glm::dvec3(want);
    return glm::dot(d, d) / 3.0;
}

// What a pixel sees on the analytic surface: the world-space view direction, the surface's (u, v)
// and its world normals (the lecture's N~, the unperturbed N, the wrong-sign N~); nullopt
// where the pixel is not compared.
struct SurfaceHit {
    glm::dvec3 view;
    glm::dvec3 bumped, flat, flipped;
};
using HitFunction = std::function<std::optional<SurfaceHit>(const Ray&)>;

class EmbmRender {
  public:
    EmbmRender(const std::filesystem::path& dir, const ImageData& latLong)
        : dir_(dir), latLong_(latLong),
          turn_(glm::mat3(glm::rotate(glm::mat4(1), glm::radians(-kRotation), {0, 1, 0}))) {}

    // The environment along world direction r, as the reference sees it.
    glm::vec3 environment(glm::dvec3 r) const {
        return kIntensity * sampleLatLong(latLong_, latLongUV(turn_ * glm::vec3(r)));
    }

    ReflectionErrors compare(const Scene& scene, const ImageData& hdr,
                             const HitFunction& hitOf) const {
        ReflectionErrors e;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const std::optional<SurfaceHit> hit =
                    hitOf(pixelRay(scene.camera, kSize, kSize, x, y));
                if (!hit) continue;
                const glm::dvec3 got(hdrTexel(hdr, x, y));
                auto reflected = [&](glm::dvec3 n) {
                    return hit->view - 2.0 * glm::dot(hit->view, n) * n;
                };
                e.sum += squaredError(got, environment(reflected(hit->bumped)));
                e.sumFlat += squaredError(got, environment(reflected(hit->flat)));
                e.sumFlipped += squaredError(got, environment(reflected(hit->flipped)));
                ++e.n;
            }
        return e;
    }

  private:
    std::filesystem::path dir_;
    const ImageData& latLong_;
    glm::mat3 turn_;
};

std::string sceneText(const std::filesystem::path& envFile, const std::string& camera,
                      const std::string& mesh, const std::string& material) {
    char text[2048];
    std::snprintf(text, sizeof text, R"([camera]
%s
[environment]
file = "%s"
rotation = %g
intensity = %g
background = false
[[mesh]]
%s
[mesh.material]
technique = "embm"
%s
[output]
width = %u
height = %u
background = [0, 0, 0]
)",
                  camera.c_str(), envFile.string().c_str(), kRotation, kIntensity, mesh.c_str(),
                  material.c_str(), kSize, kSize);
    return text;
}

void report(const char* what, const ReflectionErrors& e) {
    std::printf("[ measured ] embm %s: RMSE %.5f over %llu pixels (reflection off the "
                "unperturbed normal: %.4f, off the wrong-sign N~: %.4f)\n",
                what, e.rmse(), (unsigned long long)e.n, e.rmseFlat(), e.rmseFlipped());
}

// The built-in 2x2 plane scaled 1.5 in x and z, seen from above and in front: every
// reflected ray goes up into the environment's sky half and around it.
TEST_F(Embm, PlaneReflectsOffTheLecturesPerturbedNormal) {
    const std::filesystem::path dir = testOutputDir() / "embm";
    std::filesystem::create_directories(dir);
    const ImageData latLong = syntheticLatLong(512, 256);
    saveImage(dir / "synthetic.exr", latLong);
    const EmbmRender render(dir, latLong);
    const double half = 1.5;
    const glm::dvec3 scale(half, 1.0, half);

    for (const char* height : {"sine", "dome"})
        for (const char* lookup : {"cube", "latlong"}) {
            const std::string material = std::string("height = \"") + height +
                                         "\"\nheight_scale = 0.06\nuv_scale = [2.0, 2.0]\n"
                                         "env_lookup = \"" +
                                         lookup + "\"";
            const Scene scene = loadSceneText(
                sceneText(dir / "synthetic.exr",
                          "position = [0.0, 3.2, 2.4]\ntarget = [0.0, 0.0, 0.0]\nfov = 45",
                          "shape = \"plane\"\nscale = [1.5, 1.0, 1.5]", material),
                "embm_plane", dir);
            const ImageData hdr = renderHdr(ctx(), allocator(), scene);
            const bump::HeightField field{height, {2.0, 2.0}, 0.06, 0.0};
            const ReflectionErrors e =
                render.compare(scene, hdr, [&](const Ray& ray) -> std::optional<SurfaceHit> {
                    // The plane y = 0, world x = half * 2 (u - 1/2) (likewise z, v); not
                    // within 2 % of its edge, where a pixel may be half covered.
                    const double t = -double(ray.origin.y) / double(ray.direction.y);
                    const glm::dvec3 p = glm::dvec3(ray.origin) + t * glm::dvec3(ray.direction);
                    if (t <= 0 || std::abs(p.x) > 0.98 * half || std::abs(p.z) > 0.98 * half)
                        return std::nullopt;
                    const glm::dvec2 uv(p.x / half * 0.5 + 0.5, p.z / half * 0.5 + 0.5);
                    const bump::Normals n = bump::normalsAt(bump::plane(), field, uv);
                    return SurfaceHit{glm::dvec3(ray.direction), toWorld(n.lecture, scale),
                                      glm::dvec3(0, 1, 0), toWorld(n.flipped, scale)};
                });
            const std::string what = std::string("plane, height ") + height + ", " + lookup;
            report(what.c_str(), e);
            EXPECT_GT(e.n, 6000u) << what;
            // Bound: the GPU resamples the map (lat-long -> cube for the cube lookup), filters
            // over each pixel's footprint with mips (the bumps turn R quickly, so the footprint
            // spans several texels of the 512 x 256 map where the slope changes fast) and
            // stores RGBA16F; the reference samples level 0 at the pixel centre's exact R.
            // Measured 0.0006-0.0012.
            EXPECT_LT(e.rmse(), 0.005) << what;
            // Without the bump (or with it reversed) the picture is far off (measured ~100x).
            EXPECT_GT(e.rmseFlat(), 10 * e.rmse()) << what;
            EXPECT_GT(e.rmseFlipped(), 10 * e.rmse()) << what;
            if (e.rmse() >= 0.005)
                saveImage(dir / (std::string(height) + "_" + lookup + "_render.exr"), hdr);
        }
}

// A mesh without an analytic parametrization: the cube's top face (u along +X, v along +Z, side
// 2, like the plane) goes through bump's tangent-frame path (Pu, Pv lengths from the
// screen-space Jacobian), so it must reflect like the analytic plane.
TEST_F(Embm, CubeTopFaceFromTangentFrameReflectsLikeThePlane) {
    const std::filesystem::path dir = testOutputDir() / "embm";
    std::filesystem::create_directories(dir);
    const ImageData latLong = syntheticLatLong(512, 256);
    saveImage(dir / "synthetic.exr", latLong);
    const EmbmRender render(dir, latLong);
    const double half = 1.5, top = 0.5;
    const Scene scene =
        loadSceneText(sceneText(dir / "synthetic.exr",
                                "position = [0.0, 3.2, 2.4]\ntarget = [0.0, 0.0, 0.0]\nfov = 45",
                                "shape = \"cube\"\nscale = [1.5, 0.5, 1.5]",
                                "height = \"dome\"\nheight_scale = 0.06\nuv_scale = [2.0, 2.0]"),
                      "embm_cube", dir);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const bump::HeightField field{"dome", {2.0, 2.0}, 0.06, 0.0};
    const ReflectionErrors e =
        render.compare(scene, hdr, [&](const Ray& ray) -> std::optional<SurfaceHit> {
            const double t = (top - double(ray.origin.y)) / double(ray.direction.y);
            const glm::dvec3 p = glm::dvec3(ray.origin) + t * glm::dvec3(ray.direction);
            if (t <= 0 || std::abs(p.x) > 0.98 * half || std::abs(p.z) > 0.98 * half)
                return std::nullopt;
            const glm::dvec2 uv(p.x / half * 0.5 + 0.5, p.z / half * 0.5 + 0.5);
            const bump::Normals n = bump::normalsAt(bump::plane(), field, uv);
            const glm::dvec3 scale(half, top, half);
            return SurfaceHit{glm::dvec3(ray.direction), toWorld(n.lecture, scale),
                              glm::dvec3(0, 1, 0), toWorld(n.flipped, scale)};
        });
    report("cube top face (tangent frame), height dome, cube", e);
    EXPECT_GT(e.n, 6000u);
    EXPECT_LT(e.rmse(), 0.005);
    EXPECT_GT(e.rmseFlat(), 10 * e.rmse());
    EXPECT_GT(e.rmseFlipped(), 10 * e.rmse());
    if (e.rmse() >= 0.005) saveImage(dir / "cube_render.exr", hdr);
}

// The built-in unit sphere with egg-crate bumps (exact Pu, Pv of its parametrization, their
// lengths included); compared where the view meets it at cos > 0.3 (off the silhouette, where
// the 64 x 32 mesh's facets and the reflection's fast change dominate).
TEST_F(Embm, SphereReflectsOffTheLecturesPerturbedNormal) {
    const std::filesystem::path dir = testOutputDir() / "embm";
    std::filesystem::create_directories(dir);
    const ImageData latLong = syntheticLatLong(512, 256);
    saveImage(dir / "synthetic.exr", latLong);
    const EmbmRender render(dir, latLong);
    const Scene scene =
        loadSceneText(sceneText(dir / "synthetic.exr",
                                "position = [0.0, 0.0, 3.5]\ntarget = [0.0, 0.0, 0.0]\nfov = 40",
                                "shape = \"sphere\"",
                                "height = \"sine\"\nheight_scale = 0.02\nuv_scale = [6.0, 3.0]"),
                      "embm_sphere", dir);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const bump::HeightField field{"sine", {6.0, 3.0}, 0.02, 0.0};
    const ReflectionErrors e =
        render.compare(scene, hdr, [&](const Ray& ray) -> std::optional<SurfaceHit> {
            const auto hit = reflectOffUnitSphere(ray.origin, ray.direction);
            if (!hit || hit->cosView < 0.3f) return std::nullopt;
            // The sphere's documented parametrization P = (sin t sin p, cos t, sin t cos p),
            // p = 2 pi (u - 1/2), t = pi v, inverted at the hit.
            const glm::dvec3 p(hit->point);
            const glm::dvec2 uv(0.5 + std::atan2(p.x, p.z) / (2 * bump::kPi),
                                std::acos(std::clamp(p.y, -1.0, 1.0)) / bump::kPi);
            // Off the poles' rows, where Pu vanishes and the mesh's triangle fans meet.
            if (uv.y < 0.1 || uv.y > 0.9) return std::nullopt;
            const bump::Normals n = bump::normalsAt(bump::sphere(), field, uv);
            return SurfaceHit{glm::dvec3(ray.direction), n.lecture, glm::normalize(p), n.flipped};
        });
    report("sphere, height sine, cube", e);
    EXPECT_GT(e.n, 4000u);
    // The mirror sphere's bound (envmap_sphere_test.cpp): the mesh's facets and interpolated
    // positions against the analytic hit add to the resampling error (measured 0.0046).
    EXPECT_LT(e.rmse(), 0.01);
    EXPECT_GT(e.rmseFlat(), 5 * e.rmse()); // measured ~13x
    EXPECT_GT(e.rmseFlipped(), 5 * e.rmse());
    if (e.rmse() >= 0.01) saveImage(dir / "sphere_render.exr", hdr);
}

} // namespace
} // namespace texel::test
