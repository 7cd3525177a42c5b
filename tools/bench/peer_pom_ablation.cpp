// texel-bench-peer's BM_PeerPomAblation (issue 24): the peer's full-screen POM floor
// (parallaxmapping mode 4: castell_wall, 48 layers) rendered in one run with one part of the
// parallax technique's march or of its shading replaced at a time
// (shaders/bench/pom_ablation.frag.glsl, substituted for the built-in fragment shader while each
// renderer creates its pipelines), beside production pom at 48 layers and at 16 + 2
// false-position steps and the normal-mapped floor (the frame without a march). Each case's
// median GPU ms and its ratio to production pom 48 split the march's cost from the frame's and
// say what each choice in the march costs; "the peer's shader" is the peer's march and shading
// in texel's frame, on texel's height image.
#include "engine/render/pipeline.h"
#include "peer_scenes.h"
#include "shader_ablation.h"
#include "shaders/bench/pom_ablation_baseline.frag.h"
#include "shaders/bench/pom_ablation_lod0.frag.h"
#include "shaders/bench/pom_ablation_no_march.frag.h"
#include "shaders/bench/pom_ablation_peer.frag.h"
#include "shaders/bench/pom_ablation_peer_loop.frag.h"
#include "shaders/bench/pom_ablation_peer_march.frag.h"
#include "shaders/bench/pom_ablation_peer_shading.frag.h"
#include "shaders/bench/pom_ablation_round_lod.frag.h"
#include "shaders/bench/pom_ablation_round_search.frag.h"
#include "shaders/bench/pom_ablation_unroll2.frag.h"
#include "shaders/parallax/parallax_plain.frag.h"

#include <cstdio>

namespace texel {
namespace {

struct PomAblation {
    std::string label;
    std::span<const uint32_t> shader; // empty: the built-in shader
    std::string technique = "pom";
    int steps = 48, minSteps = 48, refine = 0;
    bool maxStart = false; // pom_accel = "max"
};

std::vector<PomAblation> pomAblations() {
    return {
        {"production pom 48", {}},
        {"production pom 16 + 2 false position", {}, "pom", 16, 16, 2},
        {"production pom 48, max-mip start", {}, "pom", 48, 48, 0, true},
        {"production pom 16 + 2, max-mip start", {}, "pom", 16, 16, 2, true},
        {"production pom 16..8 + 2 (fewer layers where steep)", {}, "pom", 16, 8, 2},
        {"production pom 16..8 + 2, max-mip start", {}, "pom", 16, 8, 2, true},
        {"production pom 12..6 + 2", {}, "pom", 12, 6, 2},
        {"normal mapping (no march)", {}, "normal"},
        {"ablation source, nothing replaced", spirvOf(spv_bench_pom_ablation_baseline_frag)},
        {"no march (shaded at s0)", spirvOf(spv_bench_pom_ablation_no_march_frag)},
        {"march at level 0", spirvOf(spv_bench_pom_ablation_lod0_frag)},
        {"march at the rounded level (bilinear)", spirvOf(spv_bench_pom_ablation_round_lod_frag)},
        {"two layers per exit test", spirvOf(spv_bench_pom_ablation_unroll2_frag)},
        {"the peer's loop at texel's level", spirvOf(spv_bench_pom_ablation_peer_loop_frag)},
        {"the peer's march (its loop, level 0)", spirvOf(spv_bench_pom_ablation_peer_march_frag)},
        {"texel's march, the peer's shading", spirvOf(spv_bench_pom_ablation_peer_shading_frag)},
        {"the peer's shader (march + shading)", spirvOf(spv_bench_pom_ablation_peer_frag)},
        {"ablation source at 16 + 2", spirvOf(spv_bench_pom_ablation_baseline_frag), "pom", 16, 16,
         2},
        {"rounded level at 16 + 2", spirvOf(spv_bench_pom_ablation_round_lod_frag), "pom", 16, 16,
         2},
        {"rounded search, trilinear refinement at 16 + 2",
         spirvOf(spv_bench_pom_ablation_round_search_frag), "pom", 16, 16, 2},
    };
}

void BM_PeerPomAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<bench::Case> frames;
    for (const PomAblation& a : pomAblations()) {
        const std::string scene =
            a.technique == "normal"
                ? bench::peerNormalFloorScene()
                : bench::peerPomFloorScene(a.steps, a.minSteps, a.refine, a.maxStart);
        renderers.push_back(bench::rendererSwapping(
            scene, "peer_pom_ablation", {{spirvOf(spv_parallax_parallax_plain_frag), a.shader}},
            kDisplayFormat, {.directDisplay = true}));
        frames.push_back(bench::gpuFrameCase(a.label, *renderers.back()));
    }
    bench::runCases(state, frames);
}

BENCHMARK(BM_PeerPomAblation)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

namespace bench {

void printPomAblation() {
    const double production = median(pomAblations().front().label);
    if (production <= 0) return; // not run (--benchmark_filter)
    std::printf("\n| POM floor (48 layers), 1280x720: what is replaced | GPU ms | / production "
                "pom 48 |\n|---|---|---|\n");
    for (const PomAblation& a : pomAblations()) {
        const double ms = median(a.label);
        std::printf("| %s | %.2f | %.2fx |\n", a.label.c_str(), ms, ms / production);
    }
}

} // namespace bench
} // namespace texel
