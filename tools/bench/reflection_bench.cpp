// texel-bench-reflections: what the reflections that render the scene again cost (issue 19;
// BENCHMARKS.md, "Reflections"), as ratios measured in the same run, 1280x720, GPU ms per frame
// (the sum of the frame's timestamps: on lavapipe only the total is right for graphics work).
//  - Planar mirror: the mirror-plane scene with its floor a mirror at mirror_resolution 1 and
//    0.5, against the same scene with the floor a plain forward plane (issue goal: <= 2x at 1).
//  - Dynamic cube map: the dynamic-cube scene (its right sphere dynamic, 128^2 and 256^2 faces)
//    against the same scene with that sphere static; the difference over six is the cost of a
//    face. With submitPerPass (exact per-pass graphics times, LAVAPIPE.md) the faces' passes
//    are also summed by name.
//  - The peer's offscreen-mirror sample (SaschaWillems/Vulkan `offscreen`): a ~100k-triangle
//    dragon 1 above a 10x10 mirror plane, camera 6 away at height 1 pitched 2.5 degrees down,
//    fov 60; its reflection target 512^2 (here mirror_resolution 0.5: 640x360, and 1). The
//    dragon is the peer's stand-in glTF when TEXEL_PEER_ASSETS (default
//    /tmp/peer/assets_standin, ../shared/peer/build_and_time.sh's) has it, else a torus.
//    Its own figure is printed for the lead to time both in one window.
// Scenes reading ../shared/assets (the courtyard environment) are skipped without it.
#include "engine/core/assets_folder.h"
#include "engine/core/error.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"

#include <cstdlib>
#include <filesystem>

namespace texel {
namespace {

using bench::Case;
using bench::median;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) throw Error("reflection bench: scene text lacks '" + from + "'");
    return text.replace(at, from.size(), to);
}

std::string sized(std::string text, uint32_t w, uint32_t h) {
    const size_t at = text.find("[output]");
    return text.substr(0, at) + "[output]\nwidth = " + std::to_string(w) +
           "\nheight = " + std::to_string(h) + "\n";
}

struct SceneCase {
    std::string key, text;
    bool perPass = false; // submitPerPass timings, summed per view
};

std::vector<SceneCase> mirrorCases() {
    const std::string mirror = sized(std::string(builtinSceneText("mirror-plane")), 1280, 720);
    const std::string tint =
        "technique = \"mirror\"\ncolor = [0.9, 0.92, 1.0]\nmirror_tint = 0.85\n";
    return {
        {"mirror-plane, floor forward", replaced(mirror, tint, "color = [0.9, 0.92, 1.0]\n")},
        {"mirror-plane, mirror 1", mirror},
        {"mirror-plane, mirror 0.5",
         replaced(mirror, "mirror_tint = 0.85\n", "mirror_tint = 0.85\nmirror_resolution = 0.5\n")},
    };
}

std::vector<SceneCase> dynamicCases() {
    const std::string scene = sized(std::string(builtinSceneText("dynamic-cube")), 1280, 720);
    const std::string dyn = "dynamic = true\ndynamic_resolution = 256\n";
    return {
        {"dynamic-cube, static sphere", replaced(scene, dyn, "")},
        {"dynamic-cube, dynamic 128",
         replaced(scene, dyn, "dynamic = true\ndynamic_resolution = 128\n")},
        {"dynamic-cube, dynamic 256", scene},
    };
}

std::string peerScene(double resolution, bool mirror) {
    const char* env = std::getenv("TEXEL_PEER_ASSETS");
    const std::filesystem::path dragon =
        std::filesystem::path(env ? env : "/tmp/peer/assets_standin") / "models/chinesedragon.gltf";
    const std::string model = std::filesystem::exists(dragon)
                                  ? "file = \"" + dragon.string() + "\"\n"
                                  : std::string("shape = \"torus\"\nscale = [0.8, 0.8, 0.8]\n");
    std::string text = R"([camera]
position = [0.0, 1.0, 6.0]
target = [0.0, 0.738, 0.0]
fov = 60
[[light]]
type = "directional"
direction = [-0.3, -1.0, -0.4]
[[mesh]]
shape = "plane"
scale = [5.0, 1.0, 5.0]
[mesh.material]
)";
    text += mirror ? "technique = \"mirror\"\nmirror_resolution = " + std::to_string(resolution) +
                         "\ncolor = [0.6, 0.6, 0.6]\n"
                   : std::string("color = [0.6, 0.6, 0.6]\n");
    text += "[[mesh]]\n" + model +
            "translate = [0.0, 1.0, 0.0]\n[mesh.material]\ncolor = [0.69, 0.1, 0.1]\n";
    text += "[output]\nwidth = 1280\nheight = 720\nbackground = [0.0, 0.0, 0.0]\n";
    return text;
}

std::vector<SceneCase> peerCases() {
    return {{"offscreen-shaped, plain plane", peerScene(1, false)},
            {"offscreen-shaped, mirror 0.5", peerScene(0.5, true)},
            {"offscreen-shaped, mirror 1", peerScene(1, true)}};
}

bool readsAssets(const std::string& text) {
    return text.find("assets:") != std::string::npos;
}

void runScenes(benchmark::State& state, const std::vector<SceneCase>& scenes) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> frames;
    for (const SceneCase& c : scenes) {
        if (readsAssets(c.text) && !std::filesystem::exists(assetsFolder())) {
            state.SkipWithError("needs ../shared/assets");
            return;
        }
        renderers.push_back(bench::renderer(loadSceneText(c.text, "reflection_bench", ".")));
        FrameRenderer& r = *renderers.back();
        frames.push_back({c.key, [&r] { return bench::timedFrame(r); }});
    }
    bench::runCases(state, frames);
}

void BM_Mirror(benchmark::State& state) {
    runScenes(state, mirrorCases());
}
void BM_DynamicCube(benchmark::State& state) {
    runScenes(state, dynamicCases());
}
void BM_PeerOffscreen(benchmark::State& state) {
    runScenes(state, peerCases());
}

// The dynamic cube's six views by exact per-pass times (each pass submitted and waited for):
// the passes named "envmap 2 cube ..." (views, mips, their uniforms), per frame.
void BM_DynamicCubePerPass(benchmark::State& state) {
    if (!std::filesystem::exists(assetsFolder())) {
        state.SkipWithError("needs ../shared/assets");
        return;
    }
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    const std::vector<std::string> sizes = {"128", "256"};
    RenderRequest request;
    request.timings = true;
    request.submitPerPass = true;
    for (const std::string& size : sizes) {
        const std::string text =
            replaced(sized(std::string(builtinSceneText("dynamic-cube")), 1280, 720),
                     "dynamic_resolution = 256", "dynamic_resolution = " + size);
        renderers.push_back(
            std::make_unique<FrameRenderer>(bench::device().ctx, bench::device().allocator,
                                            loadSceneText(text, "reflection_bench", ".")));
        renderers.back()->render(request);
    }
    for (auto _ : state) {
        double total = 0;
        for (size_t k = 0; k < sizes.size(); ++k) {
            double cube = 0, all = 0;
            for (const PassTiming& t : renderers[k]->render(request).timings) {
                all += t.ms;
                if (t.name.rfind("envmap 2 cube", 0) == 0) cube += t.ms;
            }
            bench::samples()["per pass, cube " + sizes[k]].push_back(cube);
            bench::samples()["per pass, frame " + sizes[k]].push_back(all);
            total += all;
        }
        state.SetIterationTime(total / 1000.0);
    }
}

BENCHMARK(BM_Mirror)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DynamicCube)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DynamicCubePerPass)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PeerOffscreen)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

void printRatios(const std::vector<SceneCase>& scenes) {
    const double base = median(scenes.front().key);
    for (const SceneCase& c : scenes) {
        const double ms = median(c.key);
        if (ms == 0) continue;
        std::printf("| %s | %.2f | %.2fx |\n", c.key.c_str(), ms, ms / base);
    }
}

void printTable() {
    std::printf(
        "\n| case, 1280x720 | GPU ms (median) | / the first of its group |\n|---|---|---|\n");
    printRatios(mirrorCases());
    printRatios(dynamicCases());
    printRatios(peerCases());
    const double plain = median("dynamic-cube, static sphere");
    for (const char* size : {"128", "256"}) {
        const double dyn = median(std::string("dynamic-cube, dynamic ") + size);
        if (dyn > 0)
            std::printf("\ndynamic cube %s^2: %.2f ms a frame over the static sphere, %.2f ms a "
                        "face (frame difference / 6)",
                        size, dyn - plain, (dyn - plain) / 6);
        const double cube = median(std::string("per pass, cube ") + size);
        if (cube > 0)
            std::printf("; per-pass timings: the cube's passes %.2f ms of a %.2f ms frame, %.2f ms "
                        "a face",
                        cube, median(std::string("per pass, frame ") + size), cube / 6);
    }
    std::printf("\n");
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTable();
    return 0;
}
