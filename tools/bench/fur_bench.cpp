// texel-bench-fur: the fur technique's frame time at 1280x720 against the bare sphere in the
// same run (BENCHMARKS.md, "Fur"): shell counts 8..64 (with fins), the fins' cost, the instanced
// shell draw against one draw per shell (the same shells as 32 single-shell meshes over a bare
// base), and the fur's shadow caster (a shadowed pair). Cases run in turn, one frame each per
// iteration (frame_cases.h), so load from other processes hits them alike; medians of 5.
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"

#include <cmath>
#include <string>

namespace texel {
namespace {

using bench::Case;
using bench::median;

// A floor and a furry sphere of radius 0.8 (fur 0.2 long) filling much of the view.
std::string scene(const std::string& sphereMaterial, const std::string& extraMeshes) {
    return R"(
[camera]
position = [0.0, 1.4, 3.6]
target = [0.0, 0.8, 0.0]
fov = 40
[[light]]
type = "directional"
direction = [-0.55, -0.65, -0.5]
intensity = 1.5
[[mesh]]
shape = "plane"
scale = [4.0, 1.0, 3.0]
[mesh.material]
texture = "white"
specular = 0.0
[[mesh]]
shape = "sphere"
translate = [0.0, 0.9, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
texture = "white"
color = [0.8, 0.52, 0.3]
specular = 0.25
shininess = 30
)" + sphereMaterial +
           extraMeshes + R"(
[output]
width = 1280
height = 720
)";
}

const std::string kFur = "fur_length = 0.25\nfur_density = 200\nfur_gravity = 0.3\n";

std::string furSphere(int shells, bool fins = true) {
    return scene("technique = \"fur\"\n" + kFur + "shells = " + std::to_string(shells) +
                     "\nfur_fins = " + (fins ? "true" : "false") + "\n",
                 "");
}

// The same 32 shells as 32 meshes of one shell each over the bare (forward) sphere: 33 draws
// (a single shell draws no fins: compare with "fur 32, no fins").
std::string perShellDraws() {
    std::string meshes;
    for (int k = 1; k <= 32; ++k)
        meshes += R"(
[[mesh]]
shape = "sphere"
translate = [0.0, 0.9, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
technique = "fur"
texture = "white"
color = [0.8, 0.52, 0.3]
specular = 0.25
shininess = 30
shells = 32
)" + kFur +
                  "fur_single_shell = " + std::to_string(k) + "\n";
    return scene("", meshes);
}

const int kShellCounts[] = {8, 16, 32, 64};

// The same view from 4.5 times as far: the fur on ~1.5 % of the frame instead of 27 %.
const std::string kFar = "camera.position=[0.0, 3.4, 16.5]";

void BM_Fur(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    const auto add = [&](const std::string& key, const std::string& text, bool shadows,
                         std::vector<std::string> sets = {}) {
        if (shadows) sets.push_back("light.0.shadow=true");
        renderers.push_back(bench::renderer(loadSceneText(text, "fur_bench", ".", sets)));
        FrameRenderer& r = *renderers.back();
        cases.push_back({key, [&r] { return bench::timedFrame(r); }});
    };
    add("bare", scene("", ""), false);
    for (int n : kShellCounts)
        add("fur " + std::to_string(n), furSphere(n), false);
    add("fur 32, no fins", furSphere(32, false), false);
    add("fur 32, a draw per shell", perShellDraws(), false);
    add("bare shadows", scene("", ""), true);
    add("fur 32 shadows", furSphere(32), true);
    // Level of detail at 4.5x the distance (fur_lod_distance = the near view's 3.6: 7.1 shells).
    add("bare far", scene("", ""), false, {kFar});
    add("fur 32 far", furSphere(32), false, {kFar});
    add("fur 32 far, LOD", furSphere(32), false, {kFar, "mesh.1.material.fur_lod_distance=3.6"});
    bench::runCases(state, cases);
}

BENCHMARK(BM_Fur)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);

// The fur pass alone (submitted and waited for by itself: lavapipe's exact per-pass time), to
// split its cost: the same 32 shells near (the fur on 27 % of the frame) and far (on ~1.5 %:
// the same vertices and triangles, a 20th of the fragments), fins, shading, one shell, and
// shadows (the fur's caster timed apart). "fur pass near/far": no fins, Kajiya-Kay per vertex,
// unshadowed. "before": the fur's shaders as they were (FrameVariant::uber: the light loop's
// bound and level of detail's opacity read at run time instead of specialization constants).
// Returns the fur pass's ms; the caster's ms (the "fur shadow layer" passes) into `caster`.
double furPassMs(FrameRenderer& r, double* caster) {
    RenderRequest request;
    request.timings = true;
    request.submitPerPass = true;
    double ms = 0, shadow = 0;
    for (const PassTiming& t : r.render(request).timings) {
        if (t.name.rfind("fur shadow", 0) == 0)
            shadow += t.ms;
        else if (t.name.rfind("fur", 0) == 0)
            ms += t.ms;
    }
    if (caster) *caster = shadow;
    return ms;
}

void BM_FurPass(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    const auto add = [&](const std::string& key, const std::string& text,
                         std::vector<std::string> sets, bool before = false) {
        renderers.push_back(bench::renderer(loadSceneText(text, "fur_bench", ".", sets), before));
        FrameRenderer& r = *renderers.back();
        const bool shadowed = !sets.empty() && sets.back() == "light.0.shadow=true";
        cases.push_back({key, [&r, key, shadowed] {
                             double caster = 0;
                             const double ms = furPassMs(r, &caster);
                             if (shadowed) bench::samples()[key + " caster"].push_back(caster);
                             return ms;
                         }});
    };
    for (bool before : {false, true}) {
        const std::string b = before ? "before " : "";
        add(b + "pass near", furSphere(32, false), {}, before);
        add(b + "pass far", furSphere(32, false), {kFar}, before);
        add(b + "pass near, pixel shading", furSphere(32, false),
            {"mesh.1.material.fur_shading=pixel"}, before);
        add(b + "pass near, shadows", furSphere(32, false), {"light.0.shadow=true"}, before);
    }
    add("pass near, fins", furSphere(32, true), {});
    add("pass far, fins", furSphere(32, true), {kFar});
    add("pass near, 1 shell", furSphere(1, false), {});
    add("pass far, 1 shell", furSphere(1, false), {kFar});
    bench::runCases(state, cases);
}

BENCHMARK(BM_FurPass)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);

void printPassTable() {
    if (median("pass near") == 0) return;
    std::printf("\n| fur pass alone (exact), 1280x720 | near ms | far ms | near, before | far, "
                "before |\n|---|---|---|---|---|\n");
    std::printf("| 32 shells | %.2f | %.2f | %.2f | %.2f |\n", median("pass near"),
                median("pass far"), median("before pass near"), median("before pass far"));
    std::printf("| 32 shells + fins | %.2f | %.2f | | |\n", median("pass near, fins"),
                median("pass far, fins"));
    std::printf("| 1 shell | %.2f | %.2f | | |\n", median("pass near, 1 shell"),
                median("pass far, 1 shell"));
    std::printf("| 32 shells, Kajiya-Kay per pixel | %.2f | | %.2f | |\n",
                median("pass near, pixel shading"), median("before pass near, pixel shading"));
    std::printf("| 32 shells, shadowed (one tap a pixel) | %.2f | | %.2f | |\n",
                median("pass near, shadows"), median("before pass near, shadows"));
    std::printf("| its caster (9 of 33 layers into the 2048^2 map) | %.2f | | %.2f | |\n",
                median("pass near, shadows caster"), median("before pass near, shadows caster"));
}

void printTable() {
    printPassTable();
    if (median("bare") == 0) return;
    // The fur's screen share: the projected disc of the outer shell (radius 1.0 at distance
    // |camera - centre|), fov 40, 16:9; lavapipe blends a full-screen 1280x720 layer in ~5 ms
    // (LAVAPIPE.md, trilinear), so N shells over that share cost ~ N * share * 5 ms at least.
    const double distance = std::sqrt(0.5 * 0.5 + 3.6 * 3.6);
    const double halfH = std::tan(20.0 * M_PI / 180.0), halfW = halfH * 16.0 / 9.0;
    const double r = std::tan(std::asin(1.0 / distance));
    const double share = M_PI * r * r / (4.0 * halfW * halfH);
    const double bare = median("bare");
    std::printf("\nfur's screen share %.1f %% of 1280x720\n\n", 100.0 * share);
    std::printf("| case, 1280x720 | frame GPU ms | / bare | blend bound N x share x 5 ms |\n"
                "|---|---|---|---|\n");
    std::printf("| bare sphere (forward) | %.2f | 1 | |\n", bare);
    for (int n : kShellCounts) {
        const std::string key = "fur " + std::to_string(n);
        std::printf("| %d shells | %.2f | %.2fx | %.1f ms |\n", n, median(key), median(key) / bare,
                    n * share * 5.0);
    }
    const double noFins = median("fur 32, no fins");
    std::printf("| 32 shells, no fins | %.2f | %.2fx | fins cost %+.2f ms |\n", noFins,
                noFins / bare, median("fur 32") - noFins);
    const double perShell = median("fur 32, a draw per shell");
    std::printf(
        "| 32 shells without fins, a draw per shell (33 draws) | %.2f | %.2fx | instanced / "
        "per-draw %.2f |\n",
        perShell, perShell / bare, noFins / perShell);
    const double bareFar = median("bare far");
    std::printf("| bare sphere, 4.5x as far | %.2f | 1 (far) | |\n", bareFar);
    std::printf("| 32 shells + fins, 4.5x as far | %.2f | %.2fx (far) | |\n", median("fur 32 far"),
                median("fur 32 far") / bareFar);
    std::printf("| the same, level of detail (7.1 shells) | %.2f | %.2fx (far) | LOD saves %.2f "
                "ms |\n",
                median("fur 32 far, LOD"), median("fur 32 far, LOD") / bareFar,
                median("fur 32 far") - median("fur 32 far, LOD"));
    const double bareShadows = median("bare shadows");
    std::printf("| bare, shadow map 2048 | %.2f | 1 (shadowed) | |\n", bareShadows);
    std::printf("| 32 shells, shadow map 2048 | %.2f | %.2fx (shadowed) | shadow caster + one tap "
                "a shell pixel "
                "%+.2f ms over unshadowed |\n",
                median("fur 32 shadows"), median("fur 32 shadows") / bareShadows,
                median("fur 32 shadows") - median("fur 32") - (bareShadows - bare));
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTable();
    return 0;
}
