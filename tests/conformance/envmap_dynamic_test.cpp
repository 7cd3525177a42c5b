// Dynamic cube maps (technique "envmap", dynamic = true; passes/envmap/envmap_probe.h): the
// scene without the mesh rendered each frame from its centre into the six faces of a cube map.
//  - With nothing but the environment around it, the dynamic cube holds the background pass's
//    picture of the environment in every direction, so the mirror sphere must match the CPU
//    reference of envmap_sphere_test (the view ray reflected off the analytic sphere, the
//    lat-long image sampled bilinearly at the exact direction, turned by the environment's
//    rotation, times its intensity). A face in the wrong layer, flipped or turned, or the
//    rotation or intensity applied twice, fails it: the synthetic environment differs
//    everywhere.
//  - Rough: the dynamic cube's own GGX levels (32 samples a texel) against the static cube's
//    (128), both prefiltering the same environment.
//  - Box projection of the scene's environment (env_box, capture centre the origin): against a
//    CPU reference that follows the reflected ray to the box's wall and looks the lat-long up
//    from the origin towards that point; and not the plain reflection (the box matters).
//  - Live changes: switching a sphere to dynamic, its resolution, and the box of its parallax
//    correction between frames give a fresh renderer's frame, byte for byte, and no pipeline
//    is made on a frame's path (the cube's mip pipelines are made by prepare()).
//  - One level deep: a dynamic sphere seen in a planar mirror (a view recorded by another
//    technique) reflects the environment there; the frame records under validation.
#include "engine/io/save_image.h"
#include "engine/render/pipeline_count.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/envmap_sphere_scene.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/synthetic_environment.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <set>
#include <string>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kRotation = 30, kIntensity = 1.5f;

class EnvmapDynamic : public GpuTest {};

// The environment behind the sphere too: the dynamic cube captures it.
std::string sphereScene(const std::filesystem::path& env, const std::string& material) {
    return envSphereScene({env, kRotation, kIntensity, true, material, kSize});
}

struct Rmse {
    double rmse = 0;
    uint64_t pixels = 0;
};

// Over the sphere's pixels away from its silhouette (as envmap_sphere_test).
template <class Want> Rmse sphereRmse(const Scene& scene, const ImageData& hdr, Want want) {
    double sum = 0;
    uint64_t n = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, x, y);
            const auto hit = reflectOffUnitSphere(ray.origin, ray.direction);
            if (!hit || hit->cosView < 0.3f) continue;
            const glm::dvec3 d = glm::dvec3(hdrTexel(hdr, x, y)) - glm::dvec3(want(*hit, x, y));
            sum += glm::dot(d, d) / 3;
            ++n;
        }
    return {std::sqrt(sum / double(std::max<uint64_t>(n, 1))), n};
}

TEST_F(EnvmapDynamic, CubeOfTheEnvironmentAloneMatchesTheReflectedLookup) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("envmap_dynamic");
    const glm::mat3 turn =
        glm::mat3(glm::rotate(glm::mat4(1), glm::radians(-kRotation), {0, 1, 0}));
    for (const uint32_t resolution : {64u, 128u}) {
        const Scene scene =
            loadSceneText(sphereScene(sky.file, "dynamic = true\ndynamic_resolution = " +
                                                    std::to_string(resolution)),
                          "envmap_dynamic", sky.dir);
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const Rmse e = sphereRmse(scene, hdr, [&](const SphereReflection& h, uint32_t, uint32_t) {
            return kIntensity * sampleLatLong(sky.latLong, latLongUV(turn * h.reflected));
        });
        std::printf(
            "[ measured ] dynamic cube %u^2 of the environment alone vs the CPU "
            "reflection: RMSE %.5f over %llu pixels (envmap_sphere_test, static cube: 0.0045)\n",
            resolution, e.rmse, (unsigned long long)e.pixels);
        EXPECT_GT(e.pixels, 4000u);
        // The dynamic cube resamples twice (environment cube -> background pass into the faces
        // -> the sphere), each bilinear, with mips over the footprint; a wrong face is > 0.1.
        EXPECT_LT(e.rmse, resolution == 64 ? 0.02 : 0.012) << resolution;
        if (e.rmse >= 0.012)
            saveImage(sky.dir / ("dynamic_" + std::to_string(resolution) + ".exr"), hdr);
    }
}

TEST_F(EnvmapDynamic, RoughDynamicCubeMatchesTheStaticPrefilter) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("envmap_dynamic");
    for (const double roughness : {0.3, 0.6}) {
        const std::string rough = "roughness = " + std::to_string(roughness) + "\n";
        const Scene dynamicScene =
            loadSceneText(sphereScene(sky.file, rough + "dynamic = true\ndynamic_resolution = 128"),
                          "envmap_dynamic_rough", sky.dir);
        const Scene staticScene =
            loadSceneText(sphereScene(sky.file, rough), "envmap_static_rough", sky.dir);
        const ImageData dyn = renderHdr(ctx(), allocator(), dynamicScene);
        const ImageData stat = renderHdr(ctx(), allocator(), staticScene);
        const Rmse e =
            sphereRmse(dynamicScene, dyn, [&](const SphereReflection&, uint32_t x, uint32_t y) {
                return glm::vec3(hdrTexel(stat, x, y));
            });
        std::printf("[ measured ] roughness %.1f: dynamic cube's GGX levels (32 samples) vs the "
                    "static cube's (128): RMSE %.5f over %llu pixels\n",
                    roughness, e.rmse, (unsigned long long)e.pixels);
        EXPECT_LT(e.rmse, 0.015) << roughness;
    }
}

// The exit t > 0 of the ray p + t r from the box [lo, hi] that contains p.
float boxExit(glm::vec3 p, glm::vec3 r, glm::vec3 lo, glm::vec3 hi) {
    float t = 1e30f;
    for (int a = 0; a < 3; ++a)
        if (r[a] != 0.0f) t = std::min(t, ((r[a] > 0 ? hi[a] : lo[a]) - p[a]) / r[a]);
    return t;
}

TEST_F(EnvmapDynamic, BoxProjectionOfTheEnvironmentFollowsTheBox) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("envmap_dynamic");
    const glm::mat3 turn =
        glm::mat3(glm::rotate(glm::mat4(1), glm::radians(-kRotation), {0, 1, 0}));
    // An off-centre box around the unit sphere: its walls 1.3 to 3 away.
    const glm::vec3 lo(-1.3f, -1.5f, -3.0f), hi(2.0f, 1.4f, 2.5f);
    char box[512];
    std::snprintf(box, sizeof box,
                  "env_box = true\nenv_box_min_x = %g\nenv_box_min_y = %g\nenv_box_min_z = %g\n"
                  "env_box_max_x = %g\nenv_box_max_y = %g\nenv_box_max_z = %g\n",
                  lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
    const Scene scene = loadSceneText(sphereScene(sky.file, box), "envmap_box", sky.dir);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const Rmse e = sphereRmse(scene, hdr, [&](const SphereReflection& h, uint32_t, uint32_t) {
        const glm::vec3 exit = h.point + boxExit(h.point, h.reflected, lo, hi) * h.reflected;
        return kIntensity * sampleLatLong(sky.latLong, latLongUV(turn * exit));
    });
    const Rmse plain = sphereRmse(scene, hdr, [&](const SphereReflection& h, uint32_t, uint32_t) {
        return kIntensity * sampleLatLong(sky.latLong, latLongUV(turn * h.reflected));
    });
    std::printf("[ measured ] box projection of the environment vs the CPU box projection: RMSE "
                "%.5f over %llu pixels (against the plain reflection: %.4f)\n",
                e.rmse, (unsigned long long)e.pixels, plain.rmse);
    EXPECT_LT(e.rmse, 0.01);
    EXPECT_GT(plain.rmse, 5 * e.rmse);
}

TEST_F(EnvmapDynamic, LiveChangesMatchAFreshRenderer) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("envmap_dynamic");
    std::string text = sphereScene(sky.file, "");
    text += "[[mesh]]\nshape = \"cube\"\ntranslate = [1.6, 0, 0.8]\nscale = [0.4, 0.4, 0.4]\n";
    const std::vector<std::vector<std::string>> steps = {
        {"mesh.0.material.dynamic=true", "mesh.0.material.dynamic_resolution=32"},
        {"mesh.0.material.dynamic_resolution=64"},
        {"mesh.0.material.env_box=true", "mesh.0.material.env_box_max_x=1.2"},
        {"mesh.0.material.env_box_max_x=1.5"},
    };
    FrameRenderer live(ctx(), allocator(), loadSceneText(text, "envmap_dynamic_live", sky.dir));
    live.render();
    std::vector<std::string> all;
    for (const std::vector<std::string>& step : steps) {
        const ChangeResult change = live.apply(step);
        const uint64_t pipelines = pipelinesCreated();
        const ImageData after = live.render().display;
        EXPECT_EQ(pipelinesCreated(), pipelines) << "a frame after the change made a pipeline";
        all.insert(all.end(), step.begin(), step.end());
        FrameRenderer fresh(ctx(), allocator(),
                            loadSceneText(text, "envmap_dynamic_live", sky.dir, all));
        const ImageData want = fresh.render().display;
        std::printf("[ measured ] %s: kind %s, %llu pipelines, %.1f ms; identical to a fresh "
                    "renderer: %s\n",
                    step.front().c_str(), changeKindName(change.plan.kind),
                    (unsigned long long)change.pipelinesCreated, change.milliseconds,
                    after.bytes == want.bytes ? "yes" : "no");
        EXPECT_EQ(after.bytes, want.bytes) << step.front();
    }
}

TEST_F(EnvmapDynamic, InsideAMirrorsViewTheSphereReflectsTheEnvironment) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("envmap_dynamic");
    std::string text = sphereScene(sky.file, "dynamic = true\ndynamic_resolution = 32");
    text += R"(
[[mesh]]
shape = "plane"
translate = [0, -1.2, 0]
scale = [4, 1, 4]
[mesh.material]
technique = "mirror"
[[mesh]]
shape = "cube"
translate = [1.8, 0, 0]
scale = [0.4, 0.4, 0.4]
)";
    const Scene scene = loadSceneText(text, "envmap_dynamic_mirror", sky.dir);
    const RenderResult result = renderFrame(ctx(), allocator(), scene, {.timings = true});
    // Six cube views in the main view (a mirror inside another view is not drawn), of which
    // only the +X face draws the cube at +x (each face leaves out the draws outside its
    // frustum), and the mirror's view, in which the sphere reads the environment.
    std::set<std::string> faces, drawingTheCube;
    bool mirrorSphere = false;
    for (const PassTiming& t : result.timings) {
        const size_t colon = t.name.find(": ");
        if (t.name.rfind("envmap 0 cube ", 0) == 0 && colon != std::string::npos) {
            faces.insert(t.name.substr(0, colon));
            if (t.name.find(": forward") != std::string::npos)
                drawingTheCube.insert(t.name.substr(0, colon));
        }
        mirrorSphere = mirrorSphere || t.name.rfind("mirror 1: envmap probe", 0) == 0;
    }
    std::printf("  cube face views: %zu, drawing the cube: %zu (%s); the mirror's view draws the "
                "sphere: %s\n",
                faces.size(), drawingTheCube.size(),
                drawingTheCube.empty() ? "none" : drawingTheCube.begin()->c_str(),
                mirrorSphere ? "yes" : "no");
    EXPECT_EQ(faces.size(), 6u);
    EXPECT_EQ(drawingTheCube, std::set<std::string>{"envmap 0 cube +X"});
    EXPECT_TRUE(mirrorSphere);
}

} // namespace
} // namespace texel::test
