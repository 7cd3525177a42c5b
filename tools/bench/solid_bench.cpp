// texel-bench-solid: solid textures' costs (issue 20; BENCHMARKS.md, "Solid textures"), every
// figure from this one process so the ratios share the machine's load:
//  - the bake of a solid_resolution^3 volume (passes/procedural/solid_volume.h: level 0 by one
//    compute dispatch, then its 3D mip chain), GPU timestamps per pass (right for compute on
//    lavapipe), against the bandwidth bound of the bytes it writes (RGBA16F, 8 bytes a texel,
//    the chain 1/7 more) at this run's measured memcpy rate;
//  - the same 128^3 volume generated on the CPU, single-threaded, with texel's CPU noise
//    (engine/reference/noise.h, double), as the peer's `texture3d` sample generates its 128^3
//    6-octave fractal noise on the CPU at start-up;
//  - frames shaped like that sample: a 2x2 quad 2.5 in front of a fov-60 camera, lit, 1280x720,
//    its colour a baked 128^3 6-octave fBm volume, the same fBm per fragment, or an image (the
//    forward pass with a 2D texture: the peer samples one 3D texel per fragment);
//  - displacement's levels on a detailed height image, sampled vs range-bounded.
// The per-fragment wood/marble ratios on the technique scene are texel-bench-techniques' "solid"
// rows.
#include "engine/io/save_image.h"
#include "engine/reference/noise.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/technique_params.h"
#include "frame_cases.h"
#include "passes/procedural/solid_volume.h"
#include "passes/technique.h"

#include <chrono>
#include <cmath>
#include <filesystem>

namespace texel {
namespace {

using bench::Case;
using bench::median;

const char* kQuad = R"([camera]
position = [0.0, 0.0, 2.5]
target = [0.0, 0.0, 0.0]
fov = 60
[[light]]
type = "directional"
direction = [-0.4, -0.6, -0.7]
[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
[mesh.material]
)";
const char* kOutput = "[output]\nwidth = 1280\nheight = 720\n";

Scene quadScene(const std::string& material) {
    return loadSceneText(std::string(kQuad) + material + kOutput, "solid_bench", ".");
}

std::string fbmMaterial(int resolution) {
    return "texture = \"fbm\"\nsolid_octaves = 6\nsolid_frequency = 4.0\n" +
           (resolution > 0
                ? "solid_eval = \"baked\"\nsolid_resolution = " + std::to_string(resolution) + "\n"
                : std::string());
}

struct BakeCase {
    std::string key, texture;
    int resolution;
};

std::vector<BakeCase> bakeCases() {
    return {{"bake fbm6 128", "fbm", 128},
            {"bake fbm6 256", "fbm", 256},
            {"bake wood 128", "wood", 128},
            {"bake wood 256", "wood", 256},
            {"bake marble 128", "marble", 128}};
}

Material bakeMaterial(const BakeCase& c) {
    std::string text =
        "texture = \"" + c.texture +
        "\"\nsolid_eval = \"baked\"\nsolid_resolution = " + std::to_string(c.resolution) + "\n";
    if (c.texture == "fbm") text += "solid_octaves = 6\nsolid_frequency = 4.0\n";
    Scene s = quadScene(text);
    checkTechniques(s);
    return s.meshes[0].material;
}

// Level 0's dispatch and the chain's, GPU ms.
struct BakeTimes {
    double level0 = 0, chain = 0;
};

BakeTimes bakeOnce(SolidVolumeBaker& baker, const Material& m) {
    const DerivedImage plan = *baker.plan(m, nullptr);
    RenderGraph g;
    const ImageHandle image = g.createImage("solid volume", plan.desc);
    g.exportImage(baker.record(g, m, {}, image, plan.desc), Access::SampledFragment);
    RunOptions options;
    options.timings = true;
    BakeTimes t;
    for (const PassTiming& p : g.run(bench::device().ctx, bench::device().allocator, options))
        (p.name.rfind("bake ", 0) == 0 ? t.level0 : t.chain) += p.ms;
    return t;
}

void BM_Bake(benchmark::State& state) {
    SolidVolumeBaker baker(bench::device().ctx);
    std::vector<Case> cases;
    std::vector<Material> materials;
    for (const BakeCase& c : bakeCases())
        materials.push_back(bakeMaterial(c));
    for (size_t i = 0; i < materials.size(); ++i) {
        const std::string key = bakeCases()[i].key;
        cases.push_back({key, [&baker, &materials, i, key] {
                             const BakeTimes t = bakeOnce(baker, materials[i]);
                             bench::samples()[key + " level 0"].push_back(t.level0);
                             bench::samples()[key + " chain"].push_back(t.chain);
                             return t.level0 + t.chain;
                         }});
    }
    bench::runCases(state, cases);
}

// 128^3 texels of 6-octave fBm at the volume's texel centres, one thread (the peer's generator
// uses OpenMP over 2 cores here; its own "Done in" line prints its time).
void BM_CpuGenerate(benchmark::State& state) {
    const int n = 128;
    const ref::FbmParams params{6, 2.0, 0.5, 0};
    std::vector<uint8_t> volume(size_t(n) * n * n);
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / double(n) * 4.0;
                    const double v = 0.5 + 0.5 * ref::fbm(p, params).value / 1.96875;
                    volume[(size_t(z) * n + y) * n + x] = uint8_t(std::clamp(v, 0.0, 1.0) * 255.0);
                }
        benchmark::DoNotOptimize(volume.data());
        bench::record(
            state, "cpu fbm6 128",
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
}

void BM_QuadFrames(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    const std::pair<std::string, std::string> materials[] = {
        {"quad image", "texture = \"baked:uv-grid\"\n"},
        {"quad fbm6 baked 128", fbmMaterial(128)},
        {"quad fbm6 per fragment", fbmMaterial(0)},
    };
    for (const auto& [key, material] : materials) {
        renderers.push_back(bench::renderer(quadScene(material), false, true));
        FrameRenderer& r = *renderers.back();
        cases.push_back({key, [&r] { return bench::timedFrame(r); }});
    }
    bench::runCases(state, cases);
}

// Displacement's levels on a detailed height map (passes/displacement/height_range.h): the
// sphere with a 1024^2 8-octave fBm height image (height_scale 0.15), 1280x720, tess_error_pixels
// 0.5 judged by 3 samples an edge or bounded by the min-max chain, beside level 64 everywhere
// (tests/conformance/displacement_levels_test.cpp has their errors).
std::filesystem::path detailedHeight() {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "texel_bench_solid_height.png";
    const uint32_t n = 1024;
    ImageData gray = ImageData::make(n, n, 1, PixelType::U8, ColorSpace::Linear);
    const ref::FbmParams params{8, 2.0, 0.6, 3};
    const double amplitude = ref::fbmAmplitude(params);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            const double h =
                0.5 + 0.8 * ref::fbm(glm::dvec3(8.0 * x / n, 8.0 * y / n, 0.37), params).value /
                          amplitude;
            gray.bytes[size_t(y) * n + x] =
                std::byte(uint8_t(std::lround(255.0 * std::clamp(h, 0.0, 1.0))));
        }
    saveImage(file, gray);
    return file;
}

void BM_RangeLevels(benchmark::State& state) {
    const std::string height = detailedHeight().string();
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    const std::pair<std::string, std::string> levels[] = {
        {"levels samples 0.5", "tess_error_pixels = 0.5\ntess_error_bound = \"samples\"\n"},
        {"levels range 0.5", "tess_error_pixels = 0.5\n"},
        {"levels uniform 64", "tess_uniform_level = 64.0\n"},
    };
    for (const auto& [key, level] : levels) {
        const std::string text = "[camera]\nposition = [0.3, 0.5, 2.7]\ntarget = [0.0, 0.0, 0.0]\n"
                                 "fov = 45\n[[light]]\ntype = \"directional\"\n"
                                 "direction = [-0.4, -0.6, -0.7]\n[[mesh]]\nshape = \"sphere\"\n"
                                 "[mesh.material]\ntechnique = \"displacement\"\ntexture = "
                                 "\"white\"\nheight = \"" +
                                 height + "\"\nheight_scale = 0.15\n" + level + kOutput;
        renderers.push_back(bench::renderer(loadSceneText(text, "solid_bench", "."), false, true));
        FrameRenderer& r = *renderers.back();
        cases.push_back({key, [&r] { return bench::timedFrame(r); }});
    }
    bench::runCases(state, cases);
}

BENCHMARK(bench::memcpyBenchmark)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bake)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CpuGenerate)->Iterations(2)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QuadFrames)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RangeLevels)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

void printTables() {
    const double bytesPerMs = bench::readWriteBytesPerMs();
    std::printf("\nmemcpy read+write: %.1f GB/s\n\n| bake | level 0 GPU ms | 3D mip chain ms | "
                "written MiB | bandwidth bound ms | bake / bound |\n|---|---|---|---|---|---|\n",
                bytesPerMs / 1e6);
    for (const BakeCase& c : bakeCases()) {
        const double n = c.resolution, bytes = n * n * n * 8.0 * 8.0 / 7.0;
        const double l0 = median(c.key + " level 0"), chain = median(c.key + " chain");
        const double bound = bytes / bytesPerMs;
        std::printf("| %s %d^3 | %.2f | %.2f | %.1f | %.2f | %.0fx |\n", c.texture.c_str(),
                    c.resolution, l0, chain, bytes / (1 << 20), bound, (l0 + chain) / bound);
    }
    const double cpu = median("cpu fbm6 128"), bake = median("bake fbm6 128");
    std::printf("\n128^3 6-octave fBm: GPU bake (with its chain) %.2f ms, CPU generation (one "
                "thread, double) %.1f ms: bake / CPU = %.3f\n",
                bake, cpu, bake / cpu);
    const double image = median("quad image");
    std::printf("\n| the peer's texture3d shape, 1280x720 | frame GPU ms | / image quad |\n"
                "|---|---|---|\n");
    for (const char* key : {"quad image", "quad fbm6 baked 128", "quad fbm6 per fragment"})
        std::printf("| %s | %.2f | %.2fx |\n", key, median(key), median(key) / image);
    const double uniform = median("levels uniform 64");
    std::printf(
        "\n| displacement levels, 1024^2 fBm height, 1280x720 | frame GPU ms | / uniform 64 "
        "|\n|---|---|---|\n");
    for (const char* key : {"levels samples 0.5", "levels range 0.5", "levels uniform 64"})
        std::printf("| %s | %.1f | %.2fx |\n", key, median(key), median(key) / uniform);
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTables();
    return 0;
}
