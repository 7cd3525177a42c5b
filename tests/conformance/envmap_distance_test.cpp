// The lecture's claim, measured: environment mapping is worse than ray tracing (it takes the
// environment as infinitely far) but far cheaper. A mirror sphere (the unit sphere at the origin)
// and a coloured box beside it, at distance D from the sphere's centre, in a synthetic
// environment. The reference is an independent CPU ray tracer: each pixel's view ray reflected
// off the analytic sphere, then intersected with the box (its colour: no lights, ambient 1) or
// else the lat-long image sampled bilinearly along the reflected ray. The camera looks at the
// sphere from 60 degrees off the box's direction, so the box's reflection is mid-sphere. Against
// it:
//  - static: the scene's environment alone (Blinn and Newell): the box is missing;
//  - dynamic: the cube rendered this frame from the sphere's centre (dynamic = true): the box is
//    there, but looked up along R from the centre rather than from the reflecting point, so it
//    lands off by the parallax of a point P on the sphere, which grows as the box comes near;
//  - parallax-corrected: the dynamic cube read by box projection against a proxy box whose +z
//    wall is the box's near face (env_box), which puts the box's face where the ray meets it.
// Printed: RMSE over the sphere (and over the pixels where the reference sees the box) for each
// distance. Asserted: on the box's pixels the dynamic cube beats the static map at every
// distance (it has the box) and gets better as the box recedes; near, the parallax-corrected
// cube beats both by 2x and more over the whole sphere (the dynamic cube's displaced box costs
// about as much as the static map's missing one when the box is 1.6-2.5 radii away); far, all
// three converge, dynamic below static.
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <optional>
#include <string>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kHalf = 0.5f; // the box's half side
const glm::vec3 kBoxColor(0.95f, 0.2f, 0.1f);

class EnvmapDistance : public GpuTest {};

// A smooth sky (brighter and bluer up, a slight tint along x) as an RGBA32F lat-long image.
// Smooth on purpose: box projection puts the distant environment on the proxy box's walls too,
// which turns its lookups by up to tens of degrees where no geometry is; over a smooth sky that
// costs little, so the table shows the error the box's distance causes.
ImageData skyLatLong(uint32_t w, uint32_t h) {
    ImageData img = ImageData::make(w, h, 4, PixelType::F32, ColorSpace::Linear);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const glm::vec3 d =
                latLongDirection((float(x) + 0.5f) / float(w), (float(y) + 0.5f) / float(h));
            float* p = img.data<float>() + (size_t(y) * w + x) * 4;
            p[0] = 0.3f + 0.1f * d.y + 0.05f * d.x;
            p[1] = 0.4f + 0.15f * d.y;
            p[2] = 0.55f + 0.2f * d.y - 0.05f * d.x;
            p[3] = 1;
        }
    return img;
}

// The first hit t > 0 of the ray with the box [lo, hi] (slab test).
std::optional<float> boxHit(glm::vec3 o, glm::vec3 d, glm::vec3 lo, glm::vec3 hi) {
    float t0 = 0.0f, t1 = 1e30f;
    for (int a = 0; a < 3; ++a) {
        const float inv = 1.0f / d[a];
        float tn = (lo[a] - o[a]) * inv, tf = (hi[a] - o[a]) * inv;
        if (tn > tf) std::swap(tn, tf);
        t0 = std::max(t0, tn);
        t1 = std::min(t1, tf);
        if (t0 > t1) return std::nullopt;
    }
    return t0;
}

enum class Method { Static, Dynamic, Parallax };
const char* kMethodNames[] = {"static", "dynamic", "parallax-corrected"};

std::string sceneText(const std::filesystem::path& env, float distance, Method method) {
    std::string material;
    if (method != Method::Static) material = "dynamic = true\ndynamic_resolution = 128\n";
    if (method == Method::Parallax) {
        char box[256];
        std::snprintf(box, sizeof box,
                      "env_box = true\nenv_box_min_x = -50\nenv_box_min_y = -50\n"
                      "env_box_min_z = -50\nenv_box_max_x = 50\nenv_box_max_y = 50\n"
                      "env_box_max_z = %g\n",
                      distance - kHalf);
        material += box;
    }
    char text[2048];
    std::snprintf(text, sizeof text, R"([camera]
position = [3.03109, 0, 1.75]
target = [0, 0, 0]
fov = 40
[environment]
file = "%s"
[[mesh]]
shape = "sphere"
[mesh.material]
technique = "envmap"
%s
[[mesh]]
shape = "cube"
translate = [0, 0, %g]
scale = [%g, %g, %g]
[mesh.material]
texture = "white"
color = [%g, %g, %g]
ambient = 1
specular = 0
[output]
width = %u
height = %u
background = [0, 0, 0]
)",
                  env.string().c_str(), material.c_str(), distance, kHalf, kHalf, kHalf,
                  kBoxColor.r, kBoxColor.g, kBoxColor.b, kSize, kSize);
    return text;
}

struct Errors {
    double all = 0, box = 0; // RMSE over the sphere, over the pixels that see the box
    uint64_t pixels = 0, boxPixels = 0;
};

TEST_F(EnvmapDistance, ErrorAgainstRayTracingShrinksWithDistanceAndWithDynamicOrCorrectedCubes) {
    const std::filesystem::path dir = testOutputDir() / "envmap_distance";
    std::filesystem::create_directories(dir);
    const ImageData latLong = skyLatLong(512, 256);
    saveImage(dir / "sky.exr", latLong);
    const std::vector<float> distances = {1.6f, 2.5f, 5.0f, 20.0f};
    std::vector<std::array<Errors, 3>> table;
    for (const float distance : distances) {
        const glm::vec3 lo(-kHalf, -kHalf, distance - kHalf), hi(kHalf, kHalf, distance + kHalf);
        std::array<Errors, 3> row;
        for (const Method method : {Method::Static, Method::Dynamic, Method::Parallax}) {
            const Scene scene =
                loadSceneText(sceneText(dir / "sky.exr", distance, method), "envmap_distance", dir);
            const ImageData hdr = renderHdr(ctx(), allocator(), scene);
            double sum = 0, boxSum = 0;
            Errors& e = row[size_t(method)];
            for (uint32_t y = 0; y < kSize; ++y)
                for (uint32_t x = 0; x < kSize; ++x) {
                    const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
                    const auto hit = reflectOffUnitSphere(ray.origin, ray.direction);
                    if (!hit || hit->cosView < 0.3f) continue;
                    // The box in front of the sphere hides it there.
                    const auto primary = boxHit(ray.origin, ray.direction, lo, hi);
                    if (primary && *primary < glm::length(hit->point - ray.origin)) continue;
                    const bool seesBox = boxHit(hit->point, hit->reflected, lo, hi).has_value();
                    const glm::vec3 want =
                        seesBox ? kBoxColor : sampleLatLong(latLong, latLongUV(hit->reflected));
                    const glm::dvec3 d = glm::dvec3(hdrTexel(hdr, x, y)) - glm::dvec3(want);
                    const double e2 = glm::dot(d, d) / 3;
                    sum += e2;
                    ++e.pixels;
                    if (seesBox) boxSum += e2, ++e.boxPixels;
                }
            e.all = std::sqrt(sum / double(std::max<uint64_t>(e.pixels, 1)));
            e.box = std::sqrt(boxSum / double(std::max<uint64_t>(e.boxPixels, 1)));
            if (distance == distances.front())
                saveImage(dir / (std::string(kMethodNames[size_t(method)]) + "_near.exr"), hdr);
        }
        table.push_back(row);
    }
    std::printf("[ measured ] mirror sphere (r = 1) beside a box of side %.1f at distance D, "
                "RMSE against the CPU ray tracer, %u^2:\n",
                2 * kHalf, kSize);
    std::printf("[ measured ]    D   sphere px  box px | static  dynamic  parallax | on the box: "
                "static  dynamic  parallax\n");
    for (size_t i = 0; i < distances.size(); ++i) {
        const auto& r = table[i];
        std::printf("[ measured ] %5.1f  %8llu  %6llu | %.4f  %.4f   %.4f   |             %.4f  "
                    "%.4f   %.4f\n",
                    distances[i], (unsigned long long)r[0].pixels,
                    (unsigned long long)r[0].boxPixels, r[0].all, r[1].all, r[2].all, r[0].box,
                    r[1].box, r[2].box);
    }
    // The static map lacks the box at every distance; the dynamic cube has it, displaced by the
    // parallax of the reflecting point, which shrinks as the box recedes.
    for (size_t i = 0; i < distances.size(); ++i)
        EXPECT_LT(table[i][1].box, 0.9 * table[i][0].box)
            << "dynamic on the box, D " << distances[i];
    EXPECT_LT(table.back()[1].box, 0.6 * table.front()[1].box);
    // Near (1.6 and 2.5 radii): box projection puts the box where the rays meet it.
    for (size_t i = 0; i < 2; ++i) {
        const auto& r = table[i];
        EXPECT_GT(r[0].boxPixels, 200u) << distances[i];
        EXPECT_LT(r[2].all, 0.5 * std::min(r[0].all, r[1].all)) << "D " << distances[i];
        EXPECT_LT(r[2].box, 0.5 * r[1].box) << "parallax-corrected on the box, D " << distances[i];
    }
    // Far: the box is a few pixels; all three converge to the reference, the dynamic cube below
    // the static map.
    const auto& far = table.back();
    for (size_t m = 0; m < 3; ++m)
        EXPECT_LT(far[m].all, 0.01) << kMethodNames[m];
    EXPECT_LT(far[1].all, far[0].all);
    // The static map's error falls as the box recedes (it misses less of the sphere).
    for (size_t i = 1; i < distances.size(); ++i)
        EXPECT_LT(table[i][0].all, table[i - 1][0].all) << distances[i];
}

} // namespace
} // namespace texel::test
