// texel-bench-frame: GPU time of whole frames of built-in scenes against baselines measured in
// the same run (the ratios are the result; machines here are noisy).
//
// Time is the sum of the graph's GPU timestamps over the frame's command buffer. On lavapipe
// only a command buffer's total is right for graphics work (LAVAPIPE.md), so per-pass numbers
// come from RunOptions::submitPerPass (each pass submitted and waited for on its own).
// Each benchmark renders its cases in turn, one frame each per iteration, so a burst of load
// from another process hits all of them alike; medians per case are printed as tables at the
// end (BENCHMARKS.md, "The frame").
//   default/1280x720   the default scene: variant pipelines, the uber shader, direct display
//                      output (FrameRendererOptions::directDisplay), the trivial pass
//   size/WxH           the default scene and the trivial pass at 320x180, 1280x720, 2560x1440,
//                      with wall-clock phases of FrameRenderer::render and per-pass times
//   compose            the compose scene with and without shadows, against forward alone
//   compose_perpass    its shadow pass alone at shadow_map_size 1024 and 2048
//   first_frame        FrameRenderer construction (upload, pipelines) and the first render
//   views              the default scene with a second view of it in the same graph, against
//                      one frame alone (the second view's cost / a separate frame's)
//   many_meshes        100 meshes: wall time of the CPU side of a frame (graph build, compile)
#include "frame_cases.h"
#include "trivial_pass.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"

#include <functional>
#include <memory>
#include <utility>

namespace texel {
namespace {

using bench::Case;
using bench::device;
using bench::gpuMs;
using bench::renderer;
using bench::runCases;
using bench::timedFrame;
using bench::TrivialPass;
using bench::median;
using bench::ran;
using bench::samples;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string sizeName(int w, int h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

std::vector<std::string> sizeSets(int w, int h, std::vector<std::string> more = {}) {
    more.push_back("output.width=" + std::to_string(w));
    more.push_back("output.height=" + std::to_string(h));
    return more;
}

// What FrameRenderer::render does, step by step, with a wall-clock timer around each step
// (recorded under "<prefix> <phase>"). Returns the GPU ms.
double phasedFrame(FrameRenderer& r, const std::string& prefix) {
    auto& s = samples();
    const Output& out = r.gpuScene().scene().output;
    const auto start = Clock::now();
    auto t = start;
    auto phase = [&](const char* name) {
        s[prefix + " " + name].push_back(msSince(t));
        t = Clock::now();
    };
    RenderGraph graph;
    ImageHandle display = r.addFrame(graph, VkExtent2D{out.width, out.height});
    phase("addFrame (uniforms, graph build)");
    Readback readback(device().allocator, graph, display, graph.imageDesc(display), "display");
    phase("readback buffer + pass");
    graph.compile();
    phase("graph compile");
    RunOptions options;
    options.timings = true;
    const double gpu = gpuMs(graph.run(device().ctx, device().allocator, options));
    const double runMs = msSince(t);
    phase("run (record, submit, wait)");
    s[prefix + " run minus GPU"].push_back(runMs - gpu);
    const std::string dump = graph.dump(), dot = graph.graphviz();
    benchmark::DoNotOptimize(dump.data());
    benchmark::DoNotOptimize(dot.data());
    phase("dump + graphviz");
    const ImageData image = readback.result();
    benchmark::DoNotOptimize(image.bytes.data());
    phase("readback to ImageData");
    s[prefix + " wall total"].push_back(msSince(start));
    return gpu;
}

// Per-pass times with each pass submitted alone (graphics: wall time of its submit-and-wait,
// incl. ~80 us of submit overhead), recorded under "<prefix> <pass name>".
void perPassFrame(FrameRenderer& r, const std::string& prefix) {
    RenderRequest request;
    request.timings = true;
    request.submitPerPass = true;
    for (const PassTiming& t : r.render(request).timings)
        samples()[prefix + " " + t.name].push_back(t.ms);
}

void BM_DefaultScene(benchmark::State& state) {
    const int w = int(state.range(0)), h = int(state.range(1));
    const Scene scene = loadScene("default", sizeSets(w, h));
    auto variants = renderer(scene), uber = renderer(scene, true),
         direct = renderer(scene, false, true);
    TrivialPass trivial(w, h);
    const std::string n = sizeName(w, h);
    std::vector<Case> cases = {
        {"default " + n + " variants", [&] { return timedFrame(*variants); }},
        {"default " + n + " uber", [&] { return timedFrame(*uber); }},
        {"default " + n + " direct", [&] { return timedFrame(*direct); }},
        {"trivial " + n, [&] { return trivial.frame(); }}};
    runCases(state, cases);
}

void BM_Size(benchmark::State& state) {
    const int w = int(state.range(0)), h = int(state.range(1));
    const Scene scene = loadScene("default", sizeSets(w, h));
    auto r = renderer(scene);
    TrivialPass trivial(w, h);
    const std::string n = sizeName(w, h);
    std::vector<Case> cases = {
        {"size " + n + " frame", [&] { return phasedFrame(*r, "phase " + n); }},
        {"size " + n + " trivial", [&] { return trivial.frame(); }},
        {"size " + n + " perpass", [&] {
             perPassFrame(*r, "perpass " + n);
             return 0.0;
         }}};
    runCases(state, cases);
}

// The compose scene (forward + facets meshes, a shadow-casting sun) and the same meshes all
// drawn by forward (as tests/conformance/compose_test.cpp's TechniquesAreDifferent).
Scene composeScene(bool facets, std::vector<std::string> sets) {
    if (!facets) {
        sets.push_back("mesh.2.material.technique=forward");
        sets.push_back("mesh.3.material.technique=forward");
    }
    Scene scene = loadScene("compose", sizeSets(1280, 720, sets));
    if (!facets) scene.meshes[3].material.params = {}; // facets_view belongs to facets
    return scene;
}

void BM_Compose(benchmark::State& state) {
    const std::vector<std::string> noShadow = {"light.0.shadow=false"};
    const std::vector<std::string> map1024 = {"light.0.shadow_map_size=1024"};
    auto mixed = renderer(composeScene(true, {})), mixedNo = renderer(composeScene(true, noShadow)),
         mixed1024 = renderer(composeScene(true, map1024));
    auto forward = renderer(composeScene(false, {})),
         forwardNo = renderer(composeScene(false, noShadow));
    std::vector<Case> cases = {
        {"compose shadows 2048", [&] { return timedFrame(*mixed); }},
        {"compose shadows 1024", [&] { return timedFrame(*mixed1024); }},
        {"compose no shadows", [&] { return timedFrame(*mixedNo); }},
        {"compose forward-only shadows 2048", [&] { return timedFrame(*forward); }},
        {"compose forward-only no shadows", [&] { return timedFrame(*forwardNo); }}};
    runCases(state, cases);
}

void BM_ComposePerPass(benchmark::State& state) {
    auto r2048 = renderer(composeScene(true, {}));
    auto r1024 = renderer(composeScene(true, {"light.0.shadow_map_size=1024"}));
    std::vector<Case> cases = {{"cpp 2048",
                                [&] {
                                    perPassFrame(*r2048, "compose perpass 2048");
                                    return 0.0;
                                }},
                               {"cpp 1024", [&] {
                                    perPassFrame(*r1024, "compose perpass 1024");
                                    return 0.0;
                                }}};
    runCases(state, cases);
}

// The main camera turned half round about the world's y axis: another picture of the scene.
ViewDesc secondView(const FrameRenderer& r, VkExtent2D extent) {
    ViewDesc second = r.mainView(extent);
    second.name = "second";
    second.camera.view = second.camera.view * glm::mat4(glm::mat3(-1, 0, 0, 0, 1, 0, 0, 0, -1));
    return second;
}

// Records a second view into `graph` (exported, so it is not culled) and runs the graph.
double runWithSecondView(FrameRenderer& r, RenderGraph& graph,
                         const FrameRenderer::FrameShared& shared, VkExtent2D extent) {
    graph.exportImage(r.recordView(graph, shared, secondView(r, extent)).color,
                      Access::SampledFragment);
    RunOptions options;
    options.timings = true;
    return gpuMs(graph.run(device().ctx, device().allocator, options));
}

// The default scene's frame with a second full-size view recorded in the same graph (the
// main camera's from elsewhere, exported so it is not culled).
double twoViewFrame(FrameRenderer& r) {
    const Output& out = r.gpuScene().scene().output;
    const VkExtent2D extent{out.width, out.height};
    RenderGraph graph;
    ImageHandle display = r.addFrame(graph, extent);
    graph.exportImage(display, Access::TransferSrc);
    // addFrame began the frame; the second view shares nothing but the scene with it here, so
    // it pays its own shadow maps: begin a frame for it too, as a second separate frame would.
    return runWithSecondView(r, graph, r.beginFrame(graph, extent), extent);
}

// The same frame with the second view sharing the first's shadow maps (what a mirror or a
// cube view inside a frame does).
double sharedTwoViewFrame(FrameRenderer& r) {
    const Output& out = r.gpuScene().scene().output;
    const VkExtent2D extent{out.width, out.height};
    RenderGraph graph;
    const FrameRenderer::FrameShared shared = r.beginFrame(graph, extent);
    graph.exportImage(r.recordView(graph, shared, r.mainView(extent)).color,
                      Access::SampledFragment);
    return runWithSecondView(r, graph, shared, extent);
}

void BM_Views(benchmark::State& state) {
    const Scene scene = loadScene("default", sizeSets(1280, 720));
    auto r = renderer(scene);
    std::vector<Case> cases = {
        {"views one frame", [&] { return timedFrame(*r); }},
        {"views two frames in one graph", [&] { return twoViewFrame(*r); }},
        {"views two views, shared shadows", [&] { return sharedTwoViewFrame(*r); }}};
    runCases(state, cases);
}

// 100 meshes (ten rows of spheres, cubes and tori over the default scene's plane): the wall
// time of the CPU side of a frame, addFrame (uniforms, every technique's record) and compile.
void BM_ManyMeshes(benchmark::State& state) {
    std::string text = "[camera]\nposition = [0.0, 8.0, 12.0]\n[[light]]\nshadow = true\n"
                       "[output]\nwidth = 320\nheight = 180\n";
    const char* shapes[] = {"sphere", "cube", "torus"};
    const char* techniques[] = {"forward", "bump", "normal", "facets"};
    for (int i = 0; i < 100; ++i)
        text += "[[mesh]]\nshape = \"" + std::string(shapes[i % 3]) + "\"\ntranslate = [" +
                std::to_string((i % 10) - 4.5) + ", 0.5, " + std::to_string((i / 10) - 4.5) +
                "]\nscale = [0.3, 0.3, 0.3]\n[mesh.material]\ntechnique = \"" +
                techniques[i % 4] + "\"\n";
    const Scene scene = loadSceneText(text, "many_meshes", std::filesystem::current_path());
    auto r = renderer(scene);
    for (auto _ : state) {
        auto t0 = Clock::now();
        RenderGraph graph;
        ImageHandle display = r->addFrame(graph, VkExtent2D{320, 180});
        graph.exportImage(display, Access::TransferSrc);
        samples()["many_meshes addFrame"].push_back(msSince(t0));
        auto t1 = Clock::now();
        graph.compile();
        samples()["many_meshes compile"].push_back(msSince(t1));
        samples()["many_meshes CPU side"].push_back(msSince(t0));
        graph.run(device().ctx, device().allocator);
        state.SetIterationTime(0.001);
    }
}

// Wall-clock: construction (scene upload, SATs, pipeline creation) and the first render(),
// then the steady state of render() on the same renderer.
void BM_FirstFrame(benchmark::State& state) {
    const bool uber = state.range(0) != 0;
    const std::string key = std::string("first_frame ") + (uber ? "uber" : "variants");
    const Scene scene = loadScene("default", {});
    for (auto _ : state) {
        auto t0 = Clock::now();
        auto r = renderer(scene, uber);
        samples()[key + " construct"].push_back(msSince(t0));
        t0 = Clock::now();
        r->render();
        samples()[key + " first render"].push_back(msSince(t0));
        for (int i = 0; i < 3; ++i) {
            t0 = Clock::now();
            r->render();
            samples()[key + " steady render"].push_back(msSince(t0));
        }
        state.SetIterationTime(0.001);
    }
}

// Fixed iteration counts: every case gets the same number of frames, enough for a median.
BENCHMARK(BM_DefaultScene)
    ->Args({1280, 720})
    ->Iterations(9)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Size)
    ->Args({320, 180})
    ->Args({1280, 720})
    ->Args({2560, 1440})
    ->Iterations(9)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compose)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ComposePerPass)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Views)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ManyMeshes)->Iterations(9)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FirstFrame)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void printTables() {
    std::printf("\nMedians of this run (GPU ms unless marked wall)\n");
    if (ran("default 1280x720 variants")) {
        const double v = median("default 1280x720 variants"), u = median("default 1280x720 uber"),
                     t = median("trivial 1280x720");
        std::printf(
            "\n| default 1280x720 | median ms | / trivial | / variants |\n|---|---|---|---|\n");
        std::printf("| variants | %.2f | %.1fx | 1 |\n", v, v / t);
        std::printf("| uber | %.2f | %.1fx | %.2fx |\n", u, u / t, u / v);
        const double d = median("default 1280x720 direct");
        std::printf("| variants, direct display (texel-render's PNG path) | %.2f | %.1fx | %.2fx |\n",
                    d, d / t, d / v);
        std::printf("| trivial pass | %.2f | 1 | %.3fx |\n", t, t / v);
    }
    const std::pair<int, int> sizes[] = {{320, 180}, {1280, 720}, {2560, 1440}};
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (auto [w, h] : sizes) {
        const std::string s = sizeName(w, h);
        if (!ran("size " + s + " frame")) continue;
        const double f = median("size " + s + " frame"), t = median("size " + s + " trivial");
        if (n == 0)
            std::printf("\n| default scene | frame GPU ms | trivial ms | frame / trivial |\n"
                        "|---|---|---|---|\n");
        std::printf("| %s | %.2f | %.2f | %.1fx |\n", s.c_str(), f, t, f / t);
        const double px = double(w) * h / 1e6;
        sx += px, sy += f, sxx += px * px, sxy += px * f, ++n;
    }
    if (n >= 2) {
        const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        const double fixed = (sy - slope * sx) / n;
        std::printf("\nleast-squares fit over the sizes: frame GPU ms = %.2f + %.2f per Mpixel "
                    "(1280x720: fixed %.0f %%)\n",
                    fixed, slope, 100.0 * fixed / (fixed + slope * 0.9216));
    }
    // Phases and per-pass times, every key that starts with the prefix.
    for (const char* prefix : {"phase ", "perpass ", "compose perpass "}) {
        bool any = false;
        for (const auto& [key, values] : samples()) {
            if (key.rfind(prefix, 0) != 0) continue;
            if (!any)
                std::printf(
                    "\n| %s(wall ms for phases; submit-per-pass ms) | median |\n|---|---|\n",
                    prefix);
            any = true;
            std::printf("| %s | %.3f |\n", key.c_str() + std::strlen(prefix), median(key));
        }
    }
    if (ran("compose shadows 2048")) {
        const double f = median("compose forward-only shadows 2048"),
                     fn = median("compose forward-only no shadows");
        std::printf("\n| compose 1280x720 | median ms | / forward alone (same shadows) |\n"
                    "|---|---|---|\n");
        for (const char* k :
             {"compose shadows 2048", "compose shadows 1024", "compose no shadows",
              "compose forward-only shadows 2048", "compose forward-only no shadows"}) {
            const bool noShadow = std::strstr(k, "no shadows") != nullptr;
            std::printf("| %s | %.2f | %.2fx |\n", k, median(k), median(k) / (noShadow ? fn : f));
        }
        std::printf("shadows' cost (frame with - without): 2048 %.2f ms, 1024 %.2f ms\n",
                    median("compose shadows 2048") - median("compose no shadows"),
                    median("compose shadows 1024") - median("compose no shadows"));
    }
    if (ran("views one frame")) {
        const double one = median("views one frame"), two = median("views two frames in one graph"),
                     shared = median("views two views, shared shadows");
        std::printf("\n| views, default 1280x720 | median ms | / 2 separate frames |\n"
                    "|---|---|---|\n| one frame | %.2f | %.3fx |\n"
                    "| two frames in one graph (second view + its own shadows) | %.2f | %.3fx |\n"
                    "| two views sharing the shadow maps | %.2f | %.3fx |\n",
                    one, 0.5, two, two / (2 * one), shared, shared / (2 * one));
        std::printf("second view's cost / a separate frame: %.3fx (own shadows), %.3fx (shared)\n",
                    (two - one) / one, (shared - one) / one);
    }
    if (ran("many_meshes CPU side"))
        std::printf("\n100 meshes (wall ms): addFrame %.3f, compile %.3f, CPU side %.3f\n",
                    median("many_meshes addFrame"), median("many_meshes compile"),
                    median("many_meshes CPU side"));
    for (const char* k : {"first_frame variants", "first_frame uber"}) {
        const std::string key(k);
        if (!ran(key + " construct")) continue;
        std::printf("%s (wall): construct %.0f ms, first render %.0f ms, steady render %.1f ms\n",
                    k, median(key + " construct"), median(key + " first render"),
                    median(key + " steady render"));
    }
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTables();
    return 0;
}
