// texel-bench-peer's BM_PeerNormalAblation (issue 24): the full-screen normal-mapped floor of
// the peer's parallaxmapping mode 1, rendered in one run with one part of the normal
// technique's fragment shader replaced at a time (shaders/bench/normal_ablation.frag.glsl,
// substituted for the built-in shader while each renderer creates its pipelines), beside the
// same floor drawn by forward (the base colour alone) and the technique's HDR + tonemap frame.
// Each case's median GPU ms and its ratio to the production frame say what that part costs.
#include "engine/render/pipeline.h"
#include "peer_scenes.h"
#include "shader_ablation.h"
#include "shaders/bench/normal_ablation_base_only.frag.h"
#include "shaders/bench/normal_ablation_base_unorm.frag.h"
#include "shaders/bench/normal_ablation_baseline.frag.h"
#include "shaders/bench/normal_ablation_constant.frag.h"
#include "shaders/bench/normal_ablation_no_frame.frag.h"
#include "shaders/bench/normal_ablation_no_lighting.frag.h"
#include "shaders/bench/normal_ablation_normal_lod0.frag.h"
#include "shaders/bench/normal_ablation_normal_only.frag.h"
#include "shaders/bench/normal_ablation_peer.frag.h"
#include "shaders/bench/normal_ablation_peer_lighting.frag.h"
#include "shaders/bench/normal_ablation_peer_unorm.frag.h"
#include "shaders/normal/normal.frag.h"

#include <cstdio>

namespace texel {
namespace {

struct Ablation {
    std::string label;
    std::span<const uint32_t> shader; // empty: the built-in shader
    std::string technique = "normal";
    bool direct = true;
    // Measurement only: R8G8B8A8_UNORM writes the clamped radiance without the sRGB encode
    // (not texel's picture), to see what the display target's encode costs.
    VkFormat display = kDisplayFormat;
};

std::vector<Ablation> ablations() {
    return {
        {"production (normal, direct display)", {}},
        {"ablation source, nothing replaced", spirvOf(spv_bench_normal_ablation_baseline_frag)},
        {"constant colour (no surface work)", spirvOf(spv_bench_normal_ablation_constant_frag)},
        {"base colour only (sRGB trilinear)", spirvOf(spv_bench_normal_ablation_base_only_frag)},
        {"normal map only (UNORM trilinear)", spirvOf(spv_bench_normal_ablation_normal_only_frag)},
        {"base read from a UNORM image", spirvOf(spv_bench_normal_ablation_base_unorm_frag)},
        {"normal map at level 0", spirvOf(spv_bench_normal_ablation_normal_lod0_frag)},
        {"no lighting", spirvOf(spv_bench_normal_ablation_no_lighting_frag)},
        {"the peer's lighting", spirvOf(spv_bench_normal_ablation_peer_lighting_frag)},
        {"no tangent frame / cofactor", spirvOf(spv_bench_normal_ablation_no_frame_frag)},
        {"the peer's shader (level 0, its lighting, no frame)",
         spirvOf(spv_bench_normal_ablation_peer_frag)},
        {"the peer's shader, base from UNORM", spirvOf(spv_bench_normal_ablation_peer_unorm_frag)},
        {"forward: the base colour lit, no normal map", {}, "forward"},
        {"production, HDR + tonemap", {}, "normal", false},
        {"production into a UNORM target (no sRGB encode)", {}, "normal", true,
         VK_FORMAT_R8G8B8A8_UNORM},
        {"constant colour into a UNORM target", spirvOf(spv_bench_normal_ablation_constant_frag),
         "normal", true, VK_FORMAT_R8G8B8A8_UNORM},
    };
}

void BM_PeerNormalAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<bench::Case> frames;
    for (const Ablation& a : ablations()) {
        const std::string scene = a.technique == "normal" ? bench::peerNormalFloorScene()
                                                          : bench::peerFloorScene(a.technique, "");
        renderers.push_back(bench::rendererSwapping(scene, "peer_normal_ablation",
                                                    {{spirvOf(spv_normal_normal_frag), a.shader}},
                                                    a.display, {.directDisplay = a.direct}));
        frames.push_back(bench::gpuFrameCase(a.label, *renderers.back()));
    }
    bench::runCases(state, frames);
}

BENCHMARK(BM_PeerNormalAblation)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

namespace bench {

void printNormalAblation() {
    const double production = median(ablations().front().label);
    if (production <= 0) return; // not run (--benchmark_filter)
    std::printf("\n| normal-mapped floor, 1280x720: what is replaced | GPU ms | / production |"
                "\n|---|---|---|\n");
    for (const Ablation& a : ablations()) {
        const double ms = median(a.label);
        std::printf("| %s | %.2f | %.2fx |\n", a.label.c_str(), ms, ms / production);
    }
}

} // namespace bench
} // namespace texel
