// texel-bench-solid: solid textures' costs (issue 20; BENCHMARKS.md, "Solid textures"), every
// figure from this one process so the ratios share the machine's load:
//  - the bake of a solid_resolution^3 volume (passes/procedural/solid_volume.h: level 0 by one
//    compute dispatch, then its 3D mip chain), GPU timestamps per pass (right for compute on
//    lavapipe), against the bandwidth bound of the bytes it writes (R16F for fbm, 2 bytes a
//    texel, RGBA16F for wood and marble, 8; the chain 1/7 more) at this run's measured memcpy
//    rate;
//  - the same 128^3 volume generated on the CPU, single-threaded, with texel's CPU noise
//    (engine/reference/noise.h, double), as the peer's `texture3d` sample generates its 128^3
//    6-octave fractal noise on the CPU at start-up;
//  - frames shaped like that sample: a 2x2 quad 2.5 in front of a fov-60 camera, lit, 1280x720,
//    its colour a baked 128^3 6-octave fBm volume, the same fBm per fragment, or an image (the
//    forward pass with a 2D texture: the peer samples one 3D texel per fragment), and an
//    ablation of the baked frame against the peer's choices: R8 (solid_precision = "byte"),
//    no mips (solid_mips = false), RGBA volumes (wood), the peer's 15-degree turn, its
//    lighting, no lighting, no surface work (shaders/bench/solid_ablation.frag.glsl);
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
#include "shader_ablation.h"
#include "shaders/bench/solid_ablation_constant.frag.h"
#include "shaders/bench/solid_ablation_peer_lighting.frag.h"
#include "shaders/bench/solid_ablation_peer_shader.frag.h"
#include "shaders/bench/solid_ablation_peer_at_y.frag.h"
#include "shaders/bench/solid_ablation_peer_at_object.frag.h"
#include "shaders/bench/solid_ablation_at_z_slice.frag.h"
#include "shaders/bench/solid_ablation_replica.frag.h"
#include "shaders/bench/solid_ablation_no_front.frag.h"
#include "shaders/bench/solid_ablation_no_ambient.frag.h"
#include "shaders/bench/solid_ablation_no_emission.frag.h"
#include "shaders/bench/solid_ablation_no_tint.frag.h"
#include "shaders/bench/solid_ablation_no_light_color.frag.h"
#include "shaders/bench/solid_ablation_no_spec_scale.frag.h"
#include "shaders/bench/solid_ablation_scalar_grey.frag.h"
#include "shaders/bench/solid_ablation_none_of_them.frag.h"
#include "shaders/bench/solid_ablation_grey_draw.frag.h"
#include "shaders/bench/solid_ablation_grey_light.frag.h"
#include "shaders/bench/solid_ablation_grey_all.frag.h"
#include "shaders/bench/solid_ablation_old_fetch.frag.h"
#include "shaders/bench/solid_ablation_unlit.frag.h"
#include "shaders/forward/mesh.frag.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <sys/resource.h>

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

// Bytes a texel of a baked volume format (solidVolumeFormat).
double texelBytes(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8_UNORM:
        return 1;
    case VK_FORMAT_R16_SFLOAT:
        return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
        return 4;
    default:
        return 8; // R16G16B16A16_SFLOAT
    }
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
    SolidVolumeBaker baker(bench::device().ctx, bench::device().allocator);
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

// The process's CPU time (user + system, every thread: llvmpipe's rasterizer threads too), ms.
// On a loaded 2-core machine the frames' wall time swings by tens of per cent between runs; the
// CPU time llvmpipe spends on a frame moves far less, so the quad's table gives both.
double processCpuMs() {
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
           (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// One frame of the texture3d-shaped quad: its material, the forward shader or an ablation
// variant of it (shaders/bench/solid_ablation.frag.glsl), facing the camera or turned 15 degrees
// about y as the peer's camera is (camera.setRotation(0, 15, 0) at distance 2.5).
const char* kPeerShader = "the peer's texture3d shader, R8 level 0 only, turned 15";

struct QuadCase {
    std::string key, material;
    std::span<const uint32_t> shader; // empty: the built-in forward shader
    bool turned = false;
    // Measurement only: the peer's swapchain format, B8G8R8A8_UNORM, writes the clamped radiance
    // without the sRGB encode (R8G8B8A8_UNORM here, which readback takes; not texel's picture).
    VkFormat display = kDisplayFormat;
    // Measurement only: the volume's whole mip chain even where the view provably magnifies it
    // (FrameRendererOptions::solidLevelZeroWhenMagnified = false; texel before perf7).
    bool chainAlways = false;
};

std::vector<QuadCase> quadCases() {
    const std::string fbm = fbmMaterial(128);
    const std::string wood = "texture = \"wood\"\nsolid_eval = \"baked\"\nsolid_resolution = 128\n";
    const std::string byte = "solid_precision = \"byte\"\n", level0 = "solid_mips = false\n";
    return {
        {"quad image", "texture = \"baked:uv-grid\"\n"},
        {"quad fbm6 baked 128", fbm},
        {"quad fbm6 baked 128 level 0 only", fbm + level0},
        {"quad fbm6 baked 128 R8", fbm + byte},
        {"quad fbm6 baked 128 R8 level 0 only", fbm + byte + level0},
        {"quad wood baked 128 RGBA16F", wood},
        {"quad wood baked 128 RGBA8", wood + byte},
        {"quad fbm6 baked 128 turned 15", fbm, {}, true},
        {"quad fbm6 baked 128 R8 level 0 only turned 15", fbm + byte + level0, {}, true},
        {"quad fbm6 baked 128 unlit", fbm, spirvOf(spv_bench_solid_ablation_unlit_frag)},
        {"quad fbm6 baked 128 peer lighting", fbm,
         spirvOf(spv_bench_solid_ablation_peer_lighting_frag)},
        {"quad fbm6 baked 128 into an 8-bit UNORM target (no sRGB encode)",
         fbm,
         {},
         false,
         VK_FORMAT_R8G8B8A8_UNORM},
        // The peer's frame in texel's: its shader (texture3d.frag: the volume fetched at (uv,
        // depth), its lighting) on its volume (R8, level 0 only) from its camera (turned 15),
        // the reference of the rows below (issue 20: production <= 1.0x it, one process).
        {kPeerShader, fbm + byte + level0, spirvOf(spv_bench_solid_ablation_peer_shader_frag),
         true},
        {"the peer's shader on production's volume (R16F, mips), turned 15", fbm,
         spirvOf(spv_bench_solid_ablation_peer_shader_frag), true},
        // Where the ~9 % between the two rows above goes: the volume's memory order (the
        // plane's object y is constant, so production reads a y slice, texels 32 KiB apart
        // along z; the peer reads a z slice, contiguous), the coordinate's transform.
        {"turned 15, the peer's shader at a y slice (production's memory order)", fbm,
         spirvOf(spv_bench_solid_ablation_peer_at_y_frag), true},
        {"turned 15, the peer's shader at production's coordinate", fbm,
         spirvOf(spv_bench_solid_ablation_peer_at_object_frag), true},
        {"turned 15, production reading a z slice (the peer's memory order)", fbm,
         spirvOf(spv_bench_solid_ablation_at_z_slice_frag), true},
        // Production's shading written out, then without one piece each (not the picture).
        {"turned 15, production written out", fbm, spirvOf(spv_bench_solid_ablation_replica_frag),
         true},
        {"turned 15, written out, no back-face flip", fbm,
         spirvOf(spv_bench_solid_ablation_no_front_frag), true},
        {"turned 15, written out, no ambient", fbm, spirvOf(spv_bench_solid_ablation_no_ambient_frag),
         true},
        {"turned 15, written out, no emission", fbm,
         spirvOf(spv_bench_solid_ablation_no_emission_frag), true},
        {"turned 15, written out, no draw colour", fbm, spirvOf(spv_bench_solid_ablation_no_tint_frag),
         true},
        {"turned 15, written out, no light colour", fbm,
         spirvOf(spv_bench_solid_ablation_no_light_color_frag), true},
        {"turned 15, written out, no specular scale", fbm,
         spirvOf(spv_bench_solid_ablation_no_spec_scale_frag), true},
        {"turned 15, written out, the grey as one float", fbm,
         spirvOf(spv_bench_solid_ablation_scalar_grey_frag), true},
        {"turned 15, written out, none of those pieces", fbm,
         spirvOf(spv_bench_solid_ablation_none_of_them_frag), true},
        {"turned 15, written out, the draw's colour and emission as grey", fbm,
         spirvOf(spv_bench_solid_ablation_grey_draw_frag), true},
        {"turned 15, written out, the light's colour as grey", fbm,
         spirvOf(spv_bench_solid_ablation_grey_light_frag), true},
        {"turned 15, written out, both as grey", fbm, spirvOf(spv_bench_solid_ablation_grey_all_frag),
         true},
        {"turned 15, level 0 only (solid_mips = false)", fbm + level0, {}, true},
        {"turned 15, the mip chain always (no magnification bound)", fbm, {}, true,
         kDisplayFormat, true},
        {"turned 15, as before perf7 (the chain always, the old fetch)", fbm,
         spirvOf(spv_bench_solid_ablation_old_fetch_frag), true, kDisplayFormat, true},
        {"turned 15, the peer's lighting", fbm, spirvOf(spv_bench_solid_ablation_peer_lighting_frag),
         true},
        {"turned 15, the volume's fetch as it was (clamp, size query, 3 divisions)", fbm,
         spirvOf(spv_bench_solid_ablation_old_fetch_frag), true},
        {"quad constant colour", fbm, spirvOf(spv_bench_solid_ablation_constant_frag)},
        {"quad fbm6 per fragment", fbmMaterial(0)},
    };
}

// TEXEL_SOLID_ROWS=REGEX renders only the quad cases whose key it finds, and the two references
// (production and the peer's shader), so a part of the table can be re-measured in a short run.
bool quadCaseSelected(const QuadCase& c) {
    const char* pattern = std::getenv("TEXEL_SOLID_ROWS");
    return !pattern || c.key == "quad fbm6 baked 128" || c.key == kPeerShader ||
           std::regex_search(c.key, std::regex(pattern));
}

void BM_QuadFrames(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    for (const QuadCase& c : quadCases()) {
        if (!quadCaseSelected(c)) continue;
        std::string text = std::string(kQuad) + c.material + kOutput;
        if (c.turned) {
            const double a = 15.0 * 3.14159265358979 / 180.0;
            const std::string from = "position = [0.0, 0.0, 2.5]";
            text.replace(text.find(from), from.size(),
                         "position = [" + std::to_string(2.5 * std::sin(a)) + ", 0.0, " +
                             std::to_string(2.5 * std::cos(a)) + "]");
        }
        renderers.push_back(bench::rendererSwapping(
            text, "solid_bench", {{spirvOf(spv_forward_mesh_frag), c.shader}}, c.display,
            {.directDisplay = true, .solidLevelZeroWhenMagnified = !c.chainAlways}));
        FrameRenderer& r = *renderers.back();
        const std::string key = c.key;
        cases.push_back({key, [&r, key] {
                             const double cpu0 = processCpuMs();
                             const double gpu = bench::timedFrame(r);
                             bench::samples()[key + " cpu"].push_back(processCpuMs() - cpu0);
                             return gpu;
                         }});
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

// Each table prints only the cases that ran: --benchmark_filter leaves whole benchmarks out, and
// a median of nothing would print as 0 and its ratios as nan or inf. A table none of whose cases
// ran is left out; a ratio whose reference did not run is "-".
void printBakeTable() {
    const bool memcpyRan = bench::ran("memcpy");
    if (memcpyRan)
        std::printf("\nmemcpy read+write: %.1f GB/s\n", bench::readWriteBytesPerMs() / 1e6);
    bool header = false;
    for (const BakeCase& c : bakeCases()) {
        if (!bench::ran(c.key + " level 0")) continue;
        if (!header)
            std::printf("\n| bake | level 0 GPU ms | 3D mip chain ms | written MiB | bandwidth "
                        "bound ms | bake / bound |\n|---|---|---|---|---|---|\n");
        header = true;
        const double n = c.resolution,
                     bytes = n * n * n * texelBytes(solidVolumeFormat(bakeMaterial(c))) * 8.0 / 7.0;
        const double l0 = median(c.key + " level 0"), chain = median(c.key + " chain");
        std::printf("| %s %d^3 | %.2f | %.2f | %.1f | ", c.texture.c_str(), c.resolution, l0, chain,
                    bytes / (1 << 20));
        if (memcpyRan) {
            const double bound = bytes / bench::readWriteBytesPerMs();
            std::printf("%.2f | %.0fx |\n", bound, (l0 + chain) / bound);
        } else {
            std::printf("- | - |\n"); // the bound is this run's memcpy rate
        }
    }
    if (bench::ran("cpu fbm6 128") && bench::ran("bake fbm6 128")) {
        const double cpu = median("cpu fbm6 128"), bake = median("bake fbm6 128");
        std::printf("\n128^3 6-octave fBm: GPU bake (with its chain) %.2f ms, CPU generation (one "
                    "thread, double) %.1f ms: bake / CPU = %.3f\n",
                    bake, cpu, bake / cpu);
    }
}

// "1.23x", or "-" when the reference case did not run.
std::string ratioText(double value, const std::string& reference) {
    if (!bench::ran(reference)) return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.2fx", value / median(reference));
    return text;
}

void printQuadTable() {
    bool header = false;
    for (const QuadCase& c : quadCases()) {
        if (!bench::ran(c.key)) continue;
        if (!header)
            std::printf("\n| the peer's texture3d shape, 1280x720 | frame GPU ms | / image quad | "
                        "/ production baked | / the peer's shader | process CPU ms a frame | / "
                        "production's | / the peer's shader's |\n"
                        "|---|---|---|---|---|---|---|---|\n");
        header = true;
        const double gpu = median(c.key), cpu = median(c.key + " cpu");
        std::printf("| %s | %.2f | %s | %s | %s | %.2f | %s | %s |\n", c.key.c_str(), gpu,
                    ratioText(gpu, "quad image").c_str(),
                    ratioText(gpu, "quad fbm6 baked 128").c_str(),
                    ratioText(gpu, kPeerShader).c_str(), cpu,
                    ratioText(cpu, "quad fbm6 baked 128 cpu").c_str(),
                    ratioText(cpu, std::string(kPeerShader) + " cpu").c_str());
    }
}

void printLevelsTable() {
    bool header = false;
    for (const char* key : {"levels samples 0.5", "levels range 0.5", "levels uniform 64"}) {
        if (!bench::ran(key)) continue;
        if (!header)
            std::printf("\n| displacement levels, 1024^2 fBm height, 1280x720 | frame GPU ms | / "
                        "uniform 64 |\n|---|---|---|\n");
        header = true;
        std::printf("| %s | %.1f | %s |\n", key, median(key),
                    ratioText(median(key), "levels uniform 64").c_str());
    }
}

void printTables() {
    printBakeTable();
    printQuadTable();
    printLevelsTable();
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTables();
    return 0;
}
