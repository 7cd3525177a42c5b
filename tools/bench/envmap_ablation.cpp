// texel-bench-envmap's ablations (BENCHMARKS.md, "Environment mapping"): the background pass and
// embm over the lit base, each rendered in one run with one part of its fragment shader
// replaced at a time (shaders/bench/background_ablation.frag.glsl, embm_ablation.frag.glsl,
// substituted for the built-in shader while each renderer makes its pipelines:
// tools/bench/shader_ablation.h), beside the production frames they are read against.
#include "envmap_ablation.h"

#include "engine/render/pipeline.h"
#include "passes/envmap/background_pass.h"
#include "passes/envmap/environment_map.h"
#include "shader_ablation.h"
#include "shaders/bench/background_ablation_constant.frag.h"
#include "shaders/bench/background_ablation_fetch.frag.h"
#include "shaders/bench/background_ablation_lod0.frag.h"
#include "shaders/bench/background_ablation_no_clamp.frag.h"
#include "shaders/bench/background_ablation_no_output.frag.h"
#include "shaders/bench/background_ablation_one_scale.frag.h"
#include "shaders/bench/background_nothing.vert.h"
#include "shaders/bench/background_ray_ablation_baseline.frag.h"
#include "shaders/bench/background_ray_ablation_constant.frag.h"
#include "shaders/bench/background_ray_ablation_implicit.frag.h"
#include "shaders/bench/background_ray_ablation_no_clamp.frag.h"
#include "shaders/bench/background_ray_ablation_no_select.frag.h"
#include "shaders/bench/embm_ablation_baseline.frag.h"
#include "shaders/bench/embm_ablation_no_cofactor.frag.h"
#include "shaders/bench/embm_ablation_no_fresnel.frag.h"
#include "shaders/bench/embm_ablation_no_lights.frag.h"
#include "shaders/bench/embm_ablation_smooth_const.frag.h"
#include "shaders/bench/embm_ablation_no_trig.frag.h"
#include "shaders/bench/embm_ablation_one_face.frag.h"
#include "shaders/bench/embm_ablation_mirror.frag.h"
#include "shaders/bench/embm_ablation_mirror_dir.frag.h"
#include "shaders/bench/embm_ablation_mirror_one_face.frag.h"
#include "shaders/bench/embm_ablation_mirror_smooth.frag.h"
#include "shaders/bench/embm_ablation_mirror_smooth_dir.frag.h"
#include "shaders/bench/embm_ablation_mirror_smooth_one_face.frag.h"
#include "shaders/bench/embm_ablation_smooth_n.frag.h"
#include "shaders/bench/embm_ablation_tap_bias2.frag.h"
#include "shaders/bench/embm_ablation_tap_const.frag.h"
#include "shaders/bench/embm_ablation_tap_grad.frag.h"
#include "shaders/bench/embm_ablation_tap_lod0.frag.h"
#include "shaders/bench/embm_ablation_tap_lod4.frag.h"
#include "shaders/envmap/background.frag.h"
#include "shaders/envmap/background.vert.h"
#include "shaders/envmap/background_ray.frag.h"
#include "shaders/envmap/embm.frag.h"
#include "trivial_pass.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace texel::bench {
namespace {

// `renderer`'s frame as a case: its GPU ms; also records the process's CPU ms over the frame
// (every llvmpipe thread's time, which other processes' load disturbs less than the wall
// clock the timestamps read) under `label + " cpu"`.
Case cpuAndGpuFrameCase(const std::string& label, FrameRenderer& renderer) {
    return {label, [&renderer, label] {
                timespec a{}, b{};
                clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
                RenderRequest request;
                request.timings = true;
                const double gpu = totalMs(renderer.render(request).timings);
                clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
                samples()[label + " cpu"].push_back((b.tv_sec - a.tv_sec) * 1e3 +
                                                    (b.tv_nsec - a.tv_nsec) * 1e-6);
                return gpu;
            }};
}

struct Ablation {
    std::string label;
    std::span<const uint32_t> shader; // empty: the built-in shader
    std::vector<std::string> sets;    // the scene's --set overrides (mesh cases)
    // Background cases (FrameRendererOptions::background): `rays` the viewport's rays instead of
    // the faces' geometry (`shader` then replaces background_ray.frag, else background.frag),
    // `clear` the colour cleared first (as before).
    bool rays = false, clear = false;
    // Mesh cases: the mip filter of the cube sampler the frames read
    // (FrameRendererOptions::environmentCubeMipmapMode; LINEAR is texel's).
    VkSamplerMipmapMode cubeMip = VK_SAMPLER_MIPMAP_MODE_LINEAR;
};

// TEXEL_ABLATION_CASES="a|b": only the ablations whose label contains a or b (the production
// frames, the trivial pass and the clear-only frame they are read against always run), for a
// shorter run with more iterations of a few cases.
bool selected(const Ablation& a) {
    const char* only = std::getenv("TEXEL_ABLATION_CASES");
    const bool production =
        a.shader.empty() && !a.rays && !a.clear && a.cubeMip == VK_SAMPLER_MIPMAP_MODE_LINEAR;
    if (!only || !*only || production) return true;
    std::string list = only;
    for (size_t start = 0;;) {
        const size_t bar = list.find('|', start);
        const std::string part = list.substr(start, bar - start);
        if (!part.empty() && a.label.find(part) != std::string::npos) return true;
        if (bar == std::string::npos) return false;
        start = bar + 1;
    }
}

Ablation raysCase(const std::string& label, std::span<const uint32_t> shader, bool clear = false) {
    Ablation a{label, shader};
    a.rays = true;
    a.clear = clear;
    return a;
}

// The background alone, direct display; "drawing nothing" is the production frame with no
// fragment drawn (its vertices outside the clip volume).
std::vector<Ablation> backgroundAblations() {
    return {
        {"background: production (faces, level 0, no clear)", {}},
        {"background: the colour cleared first (before)", {}, {}, false, true},
        {"background: textureLod 0", spirvOf(spv_bench_background_ablation_lod0_frag)},
        {"background: texelFetch level 0 (no filtering)",
         spirvOf(spv_bench_background_ablation_fetch_frag)},
        {"background: no tap (the face coordinate as a colour)",
         spirvOf(spv_bench_background_ablation_constant_frag)},
        {"background: the tap as it is (no intensity, exposure, clamp)",
         spirvOf(spv_bench_background_ablation_no_output_frag)},
        {"background: intensity and exposure, no clamp",
         spirvOf(spv_bench_background_ablation_no_clamp_frag)},
        {"background: one factor, no clamp", spirvOf(spv_bench_background_ablation_one_scale_frag)},
        raysCase("background rays (one triangle, per-pixel face selection)", {}),
        raysCase("background rays, the colour cleared first", {}, true),
        raysCase("background rays: texture() instead of textureLod 0",
                 spirvOf(spv_bench_background_ray_ablation_implicit_frag)),
        raysCase("background rays: no clamp (the 8-bit attachment's conversion clamps)",
                 spirvOf(spv_bench_background_ray_ablation_no_clamp_frag)),
        raysCase("background rays: no tap (the face coordinate as a colour)",
                 spirvOf(spv_bench_background_ray_ablation_constant_frag)),
        raysCase("background rays: no face selection (one face's plane; not the picture)",
                 spirvOf(spv_bench_background_ray_ablation_no_select_frag)),
        {"background: the colour cleared first (before, again)", {}, {}, false, true},
        {"background: production (again)", {}},
    };
}

const std::vector<std::string> kLit = {"material.fresnel=schlick", "material.f0=0.2"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// embm sine over the lit base (Schlick, f0 0.2), beside forward, bump and envmap.
std::vector<Ablation> embmAblations() {
    const std::vector<std::string> mirror = {"technique=embm", "material.height=sine"};
    const std::vector<std::string> embm = with(mirror, kLit);
    return {
        {"ablation: forward", {}, {"technique=forward"}},
        {"ablation: bump sine", {}, {"technique=bump", "material.height=sine"}},
        {"ablation: envmap cube, Schlick over the lit base", {}, with({"technique=envmap"}, kLit)},
        {"embm sine, Schlick over the lit base (production)", {}, embm},
        {"embm: ablation source, nothing replaced", spirvOf(spv_bench_embm_ablation_baseline_frag),
         embm},
        {"embm: the interpolated normal instead of N~",
         spirvOf(spv_bench_embm_ablation_smooth_n_frag), embm},
        {"embm: no cube tap (a constant)", spirvOf(spv_bench_embm_ablation_tap_const_frag), embm},
        {"embm: cube tap by textureGrad of the unperturbed R",
         spirvOf(spv_bench_embm_ablation_tap_grad_frag), embm},
        {"embm: cube tap at textureLod 0", spirvOf(spv_bench_embm_ablation_tap_lod0_frag), embm},
        {"embm: cube tap at textureLod 4 (32^2 faces)",
         spirvOf(spv_bench_embm_ablation_tap_lod4_frag), embm},
        {"embm: cube tap, implicit level + 2", spirvOf(spv_bench_embm_ablation_tap_bias2_frag),
         embm},
        {"embm: the interpolated normal and no cube tap",
         spirvOf(spv_bench_embm_ablation_smooth_const_frag), embm},
        {"embm: no lights (albedo as the lit base)",
         spirvOf(spv_bench_embm_ablation_no_lights_frag), embm},
        {"embm: no Schlick term", spirvOf(spv_bench_embm_ablation_no_fresnel_frag), embm},
        {"embm: no sin/cos (linear stand-ins: not the picture)",
         spirvOf(spv_bench_embm_ablation_no_trig_frag), embm},
        {"embm: N~ to world by the model's 3x3, not its cofactor",
         spirvOf(spv_bench_embm_ablation_no_cofactor_frag), embm},
        {"embm: cube sampler's mip filter NEAREST (one level a pixel)",
         {},
         embm,
         false,
         VK_SAMPLER_MIPMAP_MODE_NEAREST},
        {"ablation: envmap cube, Schlick, mip filter NEAREST",
         {},
         with({"technique=envmap"}, kLit),
         false,
         VK_SAMPLER_MIPMAP_MODE_NEAREST},
        {"embm: the tap's vector on one face (not the picture)",
         spirvOf(spv_bench_embm_ablation_one_face_frag), embm},
        // The reflection alone (embm's mirror: the tap is a larger share of the frame).
        {"embm mirror (production)", {}, mirror},
        {"embm mirror: ablation source", spirvOf(spv_bench_embm_ablation_mirror_frag), mirror},
        {"embm mirror: no tap (R as a colour)", spirvOf(spv_bench_embm_ablation_mirror_dir_frag),
         mirror},
        {"embm mirror: the smooth R", spirvOf(spv_bench_embm_ablation_mirror_smooth_frag), mirror},
        {"embm mirror: the smooth R, no tap",
         spirvOf(spv_bench_embm_ablation_mirror_smooth_dir_frag), mirror},
        {"embm mirror: one face (not the picture)",
         spirvOf(spv_bench_embm_ablation_mirror_one_face_frag), mirror},
        {"embm mirror: the smooth R on one face (not the picture)",
         spirvOf(spv_bench_embm_ablation_mirror_smooth_one_face_frag), mirror},
        {"embm mirror: mip filter NEAREST", {}, mirror, false, VK_SAMPLER_MIPMAP_MODE_NEAREST},
        {"embm mirror: the smooth R, mip filter NEAREST",
         spirvOf(spv_bench_embm_ablation_mirror_smooth_frag), mirror, false,
         VK_SAMPLER_MIPMAP_MODE_NEAREST},
        {"ablation: envmap cube mirror", {}, {"technique=envmap"}},
        {"embm sine, Schlick over the lit base (production, again)", {}, embm},
    };
}

void BM_BackgroundAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    for (const Ablation& a : backgroundAblations()) {
        if (!selected(a)) continue;
        FrameRendererOptions options;
        options.directDisplay = true;
        options.background = {a.rays, a.clear};
        const std::span<const uint32_t> builtIn =
            a.rays ? spirvOf(spv_envmap_background_ray_frag) : spirvOf(spv_envmap_background_frag);
        renderers.push_back(rendererSwapping(envmapBackgroundScene(true), "envmap_ablation",
                                             {{builtIn, a.shader}}, kDisplayFormat, options));
        cases.push_back(cpuAndGpuFrameCase(a.label, *renderers.back()));
    }
    // The reference each row is read against: the production frame drawing nothing (the same
    // passes, loads and clears: envmap_bench.cpp's BM_Background).
    renderers.push_back(rendererSwapping(
        envmapBackgroundScene(true), "envmap_ablation",
        {{spirvOf(spv_envmap_background_vert), spirvOf(spv_bench_background_nothing_vert)}},
        kDisplayFormat, {.directDisplay = true}));
    cases.push_back(cpuAndGpuFrameCase("background ablation: drawing nothing", *renderers.back()));
    TrivialPass trivial(1280, 720);
    cases.push_back({"background ablation: trivial", [&trivial] {
                         timespec a{}, b{};
                         clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
                         const double gpu = trivial.frame();
                         clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
                         samples()["background ablation: trivial cpu"].push_back(
                             (b.tv_sec - a.tv_sec) * 1e3 + (b.tv_nsec - a.tv_nsec) * 1e-6);
                         return gpu;
                     }});
    runCases(state, cases);
}

BENCHMARK(BM_BackgroundAblation)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_EmbmAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    for (const Ablation& a : embmAblations()) {
        if (!selected(a)) continue;
        FrameRendererOptions options;
        options.environmentCubeMipmapMode = a.cubeMip;
        renderers.push_back(rendererSwapping(envmapMeshScene(), "envmap_ablation",
                                             {{spirvOf(spv_envmap_embm_frag), a.shader}},
                                             kDisplayFormat, options, a.sets));
        cases.push_back(cpuAndGpuFrameCase(a.label, *renderers.back()));
    }
    runCases(state, cases);
}

BENCHMARK(BM_EmbmAblation)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

void printEnvmapAblations() {
    const double trivial = median("background ablation: trivial"),
                 clear = median("background ablation: drawing nothing");
    if (trivial > 0) {
        const double clearCpu = median("background ablation: drawing nothing cpu");
        std::printf("\n| background alone, direct display, 1280x720: what is replaced | frame GPU "
                    "ms | pass (frame - the frame drawing nothing %.2f) / trivial %.2f | process "
                    "CPU ms | pass CPU (frame - drawing nothing %.2f) / trivial CPU %.2f "
                    "|\n|---|---|---|---|---|\n",
                    clear, trivial, clearCpu, median("background ablation: trivial cpu"));
        for (const Ablation& a : backgroundAblations()) {
            const double ms = median(a.label), cpu = median(a.label + " cpu");
            if (ms == 0) continue; // not run (TEXEL_ABLATION_CASES)
            std::printf("| %s | %.2f | %.2fx | %.2f | %.2fx |\n", a.label.c_str(), ms,
                        (ms - clear) / trivial, cpu,
                        (cpu - clearCpu) / median("background ablation: trivial cpu"));
        }
    }
    const double forward = median("ablation: forward");
    if (median(embmAblations()[3].label) > 0 && forward > 0) {
        const double forwardCpu = median("ablation: forward cpu");
        std::printf("\n| 1280x720, shadows off, HDR: what is replaced | frame GPU ms | / forward "
                    "| process CPU ms | / forward |\n|---|---|---|---|---|\n");
        for (const Ablation& a : embmAblations()) {
            const double ms = median(a.label), cpu = median(a.label + " cpu");
            if (ms == 0) continue; // not run (TEXEL_ABLATION_CASES)
            std::printf("| %s | %.2f | %.2fx | %.2f | %.2fx |\n", a.label.c_str(), ms, ms / forward,
                        cpu, cpu / forwardCpu);
        }
    }
}

} // namespace texel::bench
