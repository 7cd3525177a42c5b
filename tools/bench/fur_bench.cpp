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

void BM_Fur(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    const auto add = [&](const std::string& key, const std::string& text, bool shadows) {
        std::vector<std::string> sets;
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
    bench::runCases(state, cases);
}

BENCHMARK(BM_Fur)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);

void printTable() {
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
