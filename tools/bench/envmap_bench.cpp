// texel-bench-envmap: environment mapping's costs, each as a ratio measured in the same run
// (BENCHMARKS.md, "Environment mapping"; issue 19's goals):
//  - `envmap` and `embm` frames against the forward technique on the same meshes (a floor, a
//    sphere and a torus at 1280x720, as texel-bench-techniques draws them), goal <= 1.3x;
//  - the background pass (a frame with only the environment behind it, less the same frame
//    drawing nothing: the same load and clear behaviour) against the trivial full-screen pass,
//    goal <= 2x;
//  - making a 2048x1024 lat-long map into the cube with its mips, the sphere map and the GGX
//    prefiltered levels (EnvironmentMap's make graph, per-pass GPU timestamps: compute work,
//    where lavapipe's timestamps are right) against the bandwidth bound (each pass's bytes read
//    and written at the memcpy rate measured in the same run).
// The environment is a synthetic 2048x1024 RGBA32F lat-long written to the temp folder (no
// assets needed). Cases run in turn, one frame each per iteration, so load from other
// processes hits them alike.
#include "bench_scenes.h"
#include "engine/core/image_data.h"
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "envmap_ablation.h"
#include "frame_cases.h"
#include "passes/envmap/environment_map.h"
#include "shader_ablation.h"
#include "shaders/bench/background_nothing.vert.h"
#include "shaders/envmap/background.vert.h"
#include "trivial_pass.h"

#include <cmath>
#include <filesystem>

namespace texel {
namespace {

using bench::Case;
using bench::median;
using bench::samples;

constexpr uint32_t kWidth = 1280, kHeight = 720;
constexpr uint32_t kMapWidth = 2048, kMapHeight = 1024;

// A smooth lat-long with structure everywhere (so no mip level is trivially constant).
std::filesystem::path syntheticEnvironment() {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "texel_bench_envmap_2048x1024.exr";
    if (std::filesystem::exists(file)) return file;
    ImageData img = ImageData::make(kMapWidth, kMapHeight, 4, PixelType::F32, ColorSpace::Linear);
    for (uint32_t y = 0; y < kMapHeight; ++y)
        for (uint32_t x = 0; x < kMapWidth; ++x) {
            const float u = (float(x) + 0.5f) / float(kMapWidth),
                        v = (float(y) + 0.5f) / float(kMapHeight);
            float* p = img.data<float>() + (size_t(y) * kMapWidth + x) * 4;
            p[0] = 0.5f + 0.4f * std::sin(40.0f * u) * std::cos(9.0f * v);
            p[1] = 0.5f + 0.4f * std::sin(23.0f * v + 7.0f * u);
            p[2] = 1.0f - v + 0.1f * std::cos(60.0f * u * v);
            p[3] = 1;
        }
    saveImage(file, img);
    return file;
}

std::string environmentTable(bool background) {
    return "[environment]\nfile = \"" + syntheticEnvironment().string() +
           "\"\nbackground = " + (background ? "true" : "false") + "\n";
}

} // namespace

namespace bench {

// The meshes' own cost: the environment is not drawn behind them.
std::string envmapMeshScene() {
    return environmentTable(false) + std::string(kFloorSphereTorusScene);
}

std::string envmapBackgroundScene(bool environment) {
    return (environment ? environmentTable(true) : std::string()) +
           "[camera]\nposition = [0.0, 0.0, 0.0]\ntarget = [0.3, 0.1, -1.0]\nfov = 60\n"
           "[output]\nwidth = 1280\nheight = 720\n";
}

} // namespace bench

namespace {

struct TechniqueCase {
    std::string label;
    std::vector<std::string> sets;
};

// `forward` first (the baseline).
std::vector<TechniqueCase> techniqueCases() {
    return {
        {"forward", {"technique=forward"}},
        {"envmap cube (mirror)", {"technique=envmap"}},
        {"envmap latlong (mirror)", {"technique=envmap", "material.env_lookup=latlong"}},
        {"envmap spheremap (mirror)", {"technique=envmap", "material.env_lookup=spheremap"}},
        {"envmap cube, roughness 0.3", {"technique=envmap", "material.roughness=0.3"}},
        {"envmap cube, Schlick over the lit base",
         {"technique=envmap", "material.fresnel=schlick", "material.f0=0.2"}},
        {"embm sine, cube (mirror)", {"technique=embm", "material.height=sine"}},
        {"embm sine, Schlick over the lit base",
         {"technique=embm", "material.height=sine", "material.fresnel=schlick", "material.f0=0.2"}},
    };
}

double frameMs(FrameRenderer& r) {
    RenderRequest request;
    request.timings = true;
    return bench::totalMs(r.render(request).timings);
}

void BM_Frames(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    // Shadows off: the technique's own cost (texel-bench-techniques' per-technique table).
    for (const TechniqueCase& t : techniqueCases()) {
        renderers.push_back(
            bench::renderer(loadSceneText(bench::envmapMeshScene(), "envmap_bench", ".", t.sets)));
        FrameRenderer& r = *renderers.back();
        cases.push_back({t.label, [&r] { return frameMs(r); }});
    }
    bench::runCases(state, cases);
}

BENCHMARK(BM_Frames)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

// The background pass: a frame with only the environment behind it, and the same frame with
// the background's vertices moved outside the clip volume (shaders/bench/
// background_nothing.vert.glsl): the same passes, attachments, loads and clears (the colour
// neither cleared nor loaded where the background covers the view, the depth cleared for the
// stages after it), uniforms and readback, no fragment drawn. Their difference is the drawing
// alone; the trivial pass is timed whole (its clear and its draw) and without its draw. With
// direct display (the pass writes the display format, as the trivial pass does) and HDR.
void BM_Background(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    struct Frame {
        const char* key;
        bool nothing, direct;
    };
    const Frame frames[] = {{"background, direct display", false, true},
                            {"background drawing nothing, direct display", true, true},
                            {"background, HDR + tonemap", false, false},
                            {"background drawing nothing, HDR + tonemap", true, false}};
    for (const auto& [key, nothing, direct] : frames) {
        renderers.push_back(bench::rendererSwapping(
            bench::envmapBackgroundScene(true), "envmap_bench",
            {{spirvOf(spv_envmap_background_vert),
              nothing ? spirvOf(spv_bench_background_nothing_vert) : std::span<const uint32_t>()}},
            kDisplayFormat, {.directDisplay = direct}));
        FrameRenderer& r = *renderers.back();
        cases.push_back({key, [&r] { return frameMs(r); }});
    }
    bench::TrivialPass trivial(kWidth, kHeight);
    cases.push_back({"trivial", [&trivial] { return trivial.frame(); }});
    cases.push_back({"trivial, clear only", [&trivial] { return trivial.frame(false); }});
    bench::runCases(state, cases);
}

BENCHMARK(BM_Background)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

// EnvironmentMap's make graph, timed per pass, in a renderer made for each iteration.
void BM_MakeEnvironment(benchmark::State& state) {
    const Scene scene = loadSceneText(bench::envmapBackgroundScene(true), "envmap_bench", ".");
    for (auto _ : state) {
        const std::unique_ptr<FrameRenderer> r = bench::renderer(scene);
        double total = 0;
        for (const PassTiming& t : r->environment()->makeTimings()) {
            samples()["make " + t.name].push_back(t.ms);
            total += t.ms;
        }
        state.SetIterationTime(total / 1000.0);
    }
}

BENCHMARK(BM_MakeEnvironment)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(bench::memcpyBenchmark)->Iterations(20)->UseManualTime()->Unit(benchmark::kMillisecond);

// The sum of the medians of every "make ..." pass whose name contains `part`.
double makeMs(const std::string& part) {
    double sum = 0;
    for (const auto& [key, v] : samples())
        if (key.rfind("make ", 0) == 0 && key.find(part) != std::string::npos) sum += median(key);
    return sum;
}

void printTables() {
    const double forward = median("forward");
    if (forward > 0)
        std::printf("\n| 1280x720, shadows off | frame GPU ms | / forward |\n|---|---|---|\n");
    for (const TechniqueCase& t : techniqueCases())
        if (forward > 0)
            std::printf("| %s | %.2f | %.2fx |\n", t.label.c_str(), median(t.label),
                        median(t.label) / forward);

    // Each "pass" row is the frame less the same frame drawing nothing (BM_Background): both
    // with the same load and clear behaviour, so the difference is the background's drawing.
    const double trivial = median("trivial"), trivialClear = median("trivial, clear only");
    const double trivialDraw = trivial - trivialClear;
    if (trivial > 0 && trivialDraw > 0) {
        std::printf("\n| 1280x720, BM_Background | GPU ms | / trivial pass | / trivial draw |\n"
                    "|---|---|---|---|\n"
                    "| trivial full-screen pass (its clear + one blended constant triangle, "
                    "8-bit sRGB) | %.2f | 1 | |\n"
                    "| trivial pass's draw (the pass less its clear alone, %.2f) | %.2f | %.2fx "
                    "| 1 |\n",
                    trivial, trivialClear, trivialDraw, trivialDraw / trivial);
        for (const char* mode : {"direct display", "HDR + tonemap"}) {
            const double frame = median(std::string("background, ") + mode),
                         nothing = median(std::string("background drawing nothing, ") + mode);
            std::printf("| background frame, %s (uniforms, the pass with the view's depth clear, "
                        "%s readback) | %.2f | %.2fx | |\n"
                        "| the same frame drawing nothing (same passes, loads, clears) | %.2f | "
                        "%.2fx | |\n"
                        "| **background pass, %s: its drawing** (frame less the frame drawing "
                        "nothing) | %.2f | **%.2fx** | %.2fx |\n",
                        mode, std::string(mode) == "direct display" ? "" : "tonemap,", frame,
                        frame / trivial, nothing, nothing / trivial, mode, frame - nothing,
                        (frame - nothing) / trivial, (frame - nothing) / trivialDraw);
        }
    }

    // Bytes each stage must at least read and write (RGBA16F, 8 bytes a texel): the
    // conversion reads the lat-long level 0 once and writes the six faces; a mip chain reads
    // every level but the last and writes every level but the first (1/3 of level 0 each way,
    // about); the sphere map reads the cube and writes its 2s x 2s map; the prefiltered levels
    // write 6 faces each and read the cube (at least once).
    const double s = kMapWidth / 4.0, texel = 8.0;
    const double latLong = kMapWidth * kMapHeight * texel, cube = 6 * s * s * texel;
    const double sphere = 4 * s * s * texel,
                 rate = median("memcpy") > 0 ? bench::readWriteBytesPerMs() : 0.0;
    struct Row {
        const char* label;
        double ms, bytes;
    };
    const std::vector<Row> rows = {
        {"lat-long -> cube (level 0)", makeMs("lat-long to cube"), latLong + cube},
        {"cube mips (every face and level)", makeMs("mipgen box environment cube "),
         2.0 * cube / 3.0},
        {"cube -> sphere map + its mips", makeMs("sphere map"), cube + sphere * 5.0 / 3.0},
        {"GGX prefilter, all levels", makeMs("GGX prefilter"), cube + cube * 4.0 / 3.0},
    };
    if (rate <= 0 || makeMs("lat-long to cube") <= 0) return;
    std::printf("\n| 2048x1024 lat-long, faces %dx%d | GPU ms | bound ms (bytes / memcpy "
                "rate %.1f GB/s) | / bound |\n|---|---|---|---|\n",
                int(s), int(s), rate / 1e6);
    for (const Row& r : rows)
        std::printf("| %s | %.2f | %.3f | %.1fx |\n", r.label, r.ms, r.bytes / rate,
                    r.ms / (r.bytes / rate));
    std::printf("\nmake passes (median GPU ms):\n");
    for (const auto& [key, v] : samples())
        if (key.rfind("make ", 0) == 0) std::printf("  %-56s %8.3f\n", key.c_str(), median(key));
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTables();
    texel::bench::printEnvmapAblations();
    return 0;
}
