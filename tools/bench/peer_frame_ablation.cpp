// texel-bench-peer's BM_PeerFrameAblation (issue 24): what around the normal technique's surface
// shader makes texel's normal-mapped floor dearer than the peer's parallaxmapping mode 1. One
// run renders, in turn, the floor as texel-bench-peer framed it before (the 10x10 plane seen
// from above its centre: the whole screen) and as the peer frames it (its 2x2 plane from 1.5
// back: 38 % of the screen), then on the peer's framing one of the peer's choices at a time: its
// swapchain format (B8G8R8A8_UNORM: no sRGB encode; R8G8B8A8_UNORM here, which readback takes), its
// fragment shader (shaders/bench/normal_ablation.frag.glsl PEER), nothing drawn (the frame's floor:
// clear and readback), HDR + tonemap. Two more rows time render() on the wall clock (graph, record,
// submit, wait, readback; with and without timestamps) beside the GPU timestamps' total, to see
// whether that total, which the peer bench compares with the peer's wall frame time, counts
// more than the frame's work. BM_PeerPomFraming does the same for POM's 48 layers: the old
// framing and depth, the peer's framing, the peer's framing and depth.
#include "engine/core/assets_folder.h"
#include "engine/render/pipeline.h"
#include "peer_scenes.h"
#include "shader_ablation.h"
#include "shaders/bench/normal_ablation_constant.frag.h"
#include "shaders/bench/normal_ablation_peer.frag.h"
#include "shaders/normal/normal.frag.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace texel {
namespace {

using bench::FloorFraming;

enum class Timing { Gpu, WallWithTimestamps, Wall };

struct FrameAblation {
    std::string label;
    FloorFraming framing = FloorFraming::Peer;
    std::span<const uint32_t> shader; // empty: the built-in normal.frag
    bool direct = true;
    // Measurement only: the peer's swapchain format writes the clamped radiance without the sRGB
    // encode (not texel's picture).
    VkFormat display = kDisplayFormat;
    bool lookAway = false; // the camera turned from the plane: nothing drawn
    Timing timing = Timing::Gpu;
};

const char* kBefore = "before: 10x10 floor from above its centre (the whole screen)";
const char* kPeer = "the peer's framing: 2x2 plane from 1.5 back (production)";

std::vector<FrameAblation> ablations() {
    const auto peerShader = spirvOf(spv_bench_normal_ablation_peer_frag);
    const auto constant = spirvOf(spv_bench_normal_ablation_constant_frag);
    return {
        {kBefore, FloorFraming::FullScreen},
        {"before's framing, the peer's shader", FloorFraming::FullScreen, peerShader},
        {kPeer},
        {"peer's framing, HDR + tonemap", FloorFraming::Peer, {}, false},
        {"peer's framing into an 8-bit UNORM target (no sRGB encode, as the peer's B8G8R8A8_UNORM)",
         FloorFraming::Peer,
         {},
         true,
         VK_FORMAT_R8G8B8A8_UNORM},
        {"peer's framing, the peer's shader (level-0 normal, its lighting, no frame)",
         FloorFraming::Peer, peerShader},
        {"peer's framing, the peer's shader into 8-bit UNORM", FloorFraming::Peer, peerShader, true,
         VK_FORMAT_R8G8B8A8_UNORM},
        {"peer's framing, constant colour", FloorFraming::Peer, constant},
        {"nothing drawn (camera turned away): clear + readback",
         FloorFraming::Peer,
         {},
         true,
         kDisplayFormat,
         true},
        {"peer's framing, render() wall clock with timestamps",
         FloorFraming::Peer,
         {},
         true,
         kDisplayFormat,
         false,
         Timing::WallWithTimestamps},
        {"peer's framing, render() wall clock, no timestamps",
         FloorFraming::Peer,
         {},
         true,
         kDisplayFormat,
         false,
         Timing::Wall},
        {"before's framing, render() wall clock, no timestamps",
         FloorFraming::FullScreen,
         {},
         true,
         kDisplayFormat,
         false,
         Timing::Wall},
    };
}

// The camera of the peer's framing turned to look up and away from the plane.
std::string lookingAway(std::string scene) {
    const std::string target = "target = [0.0, 0.0, 0.25]";
    const size_t at = scene.find(target);
    if (at != std::string::npos) scene.replace(at, target.size(), "target = [0.0, 2.5, 2.75]");
    return scene;
}

// The output's [output] table with a background no lit texel of the floor has.
std::string withMagentaBackground(std::string scene) {
    const size_t at = scene.find("[output]\n");
    if (at != std::string::npos) scene.insert(at + 9, "background = [1.0, 0.0, 1.0]\n");
    return scene;
}

std::unique_ptr<FrameRenderer> makeRenderer(const FrameAblation& a, const std::string& scene) {
    return bench::rendererSwapping(scene, "peer_frame_ablation",
                                   {{spirvOf(spv_normal_normal_frag), a.shader}}, a.display,
                                   {.directDisplay = a.direct});
}

// The share of the screen the floor covers in `framing`: pixels that are not the background.
double coverage(FloorFraming framing) {
    FrameAblation a;
    const std::string scene = withMagentaBackground(bench::peerNormalFloorScene(framing));
    const ImageData image = makeRenderer(a, scene)->render(RenderRequest{}).display;
    size_t covered = 0;
    const size_t pixels = size_t(image.width) * image.height;
    for (size_t i = 0; i < pixels; ++i) {
        const std::byte* p = image.bytes.data() + i * image.pixelSize();
        covered += !(p[0] == std::byte{255} && p[1] == std::byte{0} && p[2] == std::byte{255});
    }
    return double(covered) / double(pixels);
}

void BM_PeerFrameAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<bench::Case> frames;
    for (const FrameAblation& a : ablations()) {
        std::string scene = bench::peerNormalFloorScene(a.framing);
        if (a.lookAway) scene = lookingAway(scene);
        renderers.push_back(makeRenderer(a, scene));
        FrameRenderer& r = *renderers.back();
        const Timing timing = a.timing;
        frames.push_back({a.label, [&r, timing] {
                              RenderRequest request;
                              request.timings = timing != Timing::Wall;
                              const auto start = std::chrono::steady_clock::now();
                              const RenderResult result = r.render(request);
                              const double wall = std::chrono::duration<double, std::milli>(
                                                      std::chrono::steady_clock::now() - start)
                                                      .count();
                              return timing == Timing::Gpu ? bench::totalMs(result.timings) : wall;
                          }});
    }
    bench::runCases(state, frames);
}

BENCHMARK(BM_PeerFrameAblation)->Iterations(9)->UseManualTime()->Unit(benchmark::kMillisecond);

// POM's share of the same correction: 48 fixed layers (the peer's mode 4) at the old framing
// and depth, at the peer's framing with the old depth, and at the peer's framing and depth.
struct PomRow {
    std::string label;
    FloorFraming framing;
    const char* heightScale;
};

std::vector<PomRow> pomRows() {
    return {{"POM 48: before's framing, before's depth (0.05: 0.025 of uv)",
             FloorFraming::FullScreen, "0.05"},
            {"POM 48: the peer's framing, before's depth (0.05: 0.025 of uv)", FloorFraming::Peer,
             "0.05"},
            {"POM 48: the peer's framing and depth (0.2: 0.1 of uv)", FloorFraming::Peer, "0.2"}};
}

void BM_PeerPomFraming(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<bench::Case> frames;
    const std::string height =
        "height = \"" + (assetsFolder() / "castell_wall/castell_wall_gk_v01_hm.jpg").string() +
        "\"\n";
    const std::string normalMap =
        "normal_map = \"" + (assetsFolder() / "castell_wall/castell_wall_gk_v01_nm.jpg").string() +
        "\"\nnormal_green = \"directx\"\n";
    for (const PomRow& row : pomRows()) {
        const std::string scene =
            bench::peerFloorScene("pom",
                                  height + normalMap + "height_scale = " + row.heightScale +
                                      "\nparallax_steps = 48\nparallax_min_steps = 48\n",
                                  row.framing);
        renderers.push_back(makeRenderer(FrameAblation{}, scene));
        frames.push_back(bench::gpuFrameCase(row.label, *renderers.back()));
    }
    bench::runCases(state, frames);
}

BENCHMARK(BM_PeerPomFraming)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

namespace bench {

void printFrameAblation() {
    const double before = median(kBefore), peer = median(kPeer);
    if (before <= 0 || peer <= 0) return; // not run (--benchmark_filter)
    std::printf("\n| normal-mapped floor, 1280x720 | ms | / before | / peer's framing |"
                "\n|---|---|---|---|\n");
    for (const FrameAblation& a : ablations()) {
        const double ms = median(a.label);
        std::printf("| %s | %.2f | %.2fx | %.2fx |\n", a.label.c_str(), ms, ms / before, ms / peer);
    }
    std::printf("\nscreen covered by the floor: before %.1f %%, the peer's framing %.1f %%\n",
                100.0 * coverage(FloorFraming::FullScreen), 100.0 * coverage(FloorFraming::Peer));
}

void printPomFraming() {
    const double first = median(pomRows().front().label);
    if (first <= 0) return; // not run
    std::printf(
        "\n| POM 48 layers, 1280x720, direct display | GPU ms | / before |\n|---|---|---|\n");
    for (const PomRow& row : pomRows()) {
        const double ms = median(row.label);
        std::printf("| %s | %.2f | %.2fx |\n", row.label.c_str(), ms, ms / first);
    }
}

} // namespace bench
} // namespace texel
