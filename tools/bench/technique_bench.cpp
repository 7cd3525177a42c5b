// texel-bench-techniques: the frame time of each surface technique on the same scene, as a
// ratio to the forward technique measured in the same run (BENCHMARKS.md, "Techniques").
//
// The scene (bench_scenes.h) is a floor, a sphere and a torus under one light at 1280x720, textured
// with a uv-grid image; each case draws every mesh with one technique, its parameters set on
// every material (--set material.KEY=V). Cases run in turn, one frame each per iteration, so
// load from other processes hits them alike. Shadows are off in the per-technique table (the
// technique's own cost) and on in a second pair. Cases that read ../shared/assets are skipped
// when it is not there (TEXEL_ASSETS overrides its path).
#include "bench_scenes.h"
#include "engine/core/assets_folder.h"
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"

#include <filesystem>

namespace texel {
namespace {

using bench::Case;
using bench::median;

struct Technique {
    std::string label;
    std::vector<std::string> sets; // besides technique=...
    bool needsAssets = false;
};

// The techniques compared; `forward` first (the baseline).
std::vector<Technique> techniqueCases() {
    const std::string rock = (assetsFolder() / "rockwall" / "rockwall_height.bmp").string();
    const std::string castell = (assetsFolder() / "castell_wall" / "castell_wall_gk_v01_nm.jpg").string();
    return {
        {"forward", {"technique=forward"}},
        {"bump sine (function)", {"technique=bump", "material.height=sine"}},
        {"bump rockwall (height image)", {"technique=bump", "material.height=" + rock}, true},
        {"normal, map derived from sine", {"technique=normal", "material.height=sine"}},
        {"normal, castell_wall normal map",
         {"technique=normal", "material.normal_map=" + castell, "material.normal_green=directx"},
         true},
        // Solid textures (issue 20): per fragment (4-octave fBm / turbulence) and baked once
        // into a 128^3 volume shared by the three meshes (the same material).
        {"forward, solid wood (4-octave fBm)", {"technique=forward", "material.texture=wood"}},
        {"forward, solid marble (4-octave turbulence)",
         {"technique=forward", "material.texture=marble"}},
        {"forward, solid wood baked 128^3",
         {"technique=forward", "material.texture=wood", "material.solid_eval=baked",
          "material.solid_resolution=128"}},
    };
}

bool available(const Technique& t) {
    return !t.needsAssets || std::filesystem::exists(assetsFolder());
}

void BM_Techniques(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    const std::vector<Technique> list = techniqueCases();
    for (size_t i = 0; i < list.size(); ++i) {
        const Technique& t = list[i];
        if (!available(t)) continue;
        for (bool shadows : {false, true}) {
            if (shadows && i > 1) continue; // the shadowed pair: forward and the next one
            std::vector<std::string> sets = t.sets;
            if (shadows) sets.push_back("light.0.shadow=true");
            const Scene scene =
                loadSceneText(bench::kFloorSphereTorusScene, "technique_bench", ".", sets);
            renderers.push_back(bench::renderer(scene));
            FrameRenderer& r = *renderers.back();
            cases.push_back({t.label + (shadows ? " shadows" : ""),
                             [&r] { return bench::timedFrame(r); }});
        }
    }
    bench::runCases(state, cases);
}

BENCHMARK(BM_Techniques)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

void printTable() {
    const double forward = median("forward"), forwardShadows = median("forward shadows");
    std::printf("\n| technique, 1280x720 | frame GPU ms | / forward |\n|---|---|---|\n");
    for (const Technique& t : techniqueCases()) {
        if (!available(t)) continue;
        std::printf("| %s | %.2f | %.2fx |\n", t.label.c_str(), median(t.label),
                    median(t.label) / forward);
    }
    const std::string second = techniqueCases()[1].label + " shadows";
    std::printf("| forward, shadow map 2048 | %.2f | 1 (shadowed) |\n", forwardShadows);
    std::printf("| %s, shadow map 2048 | %.2f | %.2fx (shadowed) |\n",
                techniqueCases()[1].label.c_str(), median(second), median(second) / forwardShadows);
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTable();
    return 0;
}
