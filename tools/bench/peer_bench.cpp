// texel-bench-peer: texel's frames of the work the peer (Sascha Willems' Vulkan samples, timed
// by ../shared/peer/build_and_time.sh on this same lavapipe) renders in its `texture` and
// `parallaxmapping` modes 1 and 4 and `texturecubemap` (sphere), at 1280x720, printed beside the
// peer's figures as ratios (issues 24 and 19; BENCHMARKS.md, "Against the peer").
//
// The scenes copy the peer's: the 2x2 quad 2.5 in front of a fov-60 camera (27 % of the
// screen), lit by one light, a 512^2-class texture with mips; the peer's 2x2 floor seen from
// 1.25 up and 1.5 back at 45 degrees (38 % of the screen, floorScene), castell_wall's colour and
// normal map; the same with parallax occlusion mapping at a fixed 48 layers through
// castell_wall's height map, as deep as the peer's (0.1 of the uv range), shaded by its normal
// map as the peer's is; beside it pom at 16 layers and two false-position steps
// (pom_refine), as accurate as the 48 layers (ParallaxAssets), and texel's answer: 16..8 layers
// by the view angle and the same two steps. No shadows (the peer has none).
//
// The peer's figures are its median ms per frame *including* acquire and present; texel's are
// GPU ms per frame without present (the sum of the frame's timestamps), so a ratio <= 1 here is
// texel doing the same work in at most the peer's time less its present. By default the peer's
// figures are those of ../shared/LAVAPIPE.md; TEXEL_PEER_RESULTS=WORK/results_standin.tsv (the
// script's output, run right before this bench) takes them from the same window instead.
#include "engine/core/assets_folder.h"
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"
#include "peer_scenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace texel {
namespace {

using bench::Case;
using bench::median;

// An asset's path, or the built-in stand-in when ../shared/assets is absent.
std::string asset(const std::string& rel, const std::string& standIn) {
    const std::filesystem::path p = assetsFolder() / rel;
    return std::filesystem::exists(p) ? p.string() : standIn;
}

const char* kOutput = "[output]\nwidth = 1280\nheight = 720\n";
const char* kLight = "[[light]]\ntype = \"directional\"\ndirection = [-0.4, -0.6, -0.7]\n";

// The peer's texture sample: its 2x2 quad 2.5 in front of a look-at camera turned 15 degrees
// about y (texture.cpp at 9c8e787: setPosition(0, 0, -2.5), setRotation(0, 15, 0)), here the
// camera moved 15 degrees round the quad at the same distance, which is the same picture up to
// a mirror; its sampler is trilinear with the device's maximum anisotropy (16 on lavapipe), here
// filter = "anisotropic" (16x).
// `degrees`: the camera's turn about the quad (15 the peer's; 0 facing it, the framing before
// 3bfdbd2).
std::string quadScene(double degrees = 15.0, const std::string& filter = "anisotropic") {
    const double a = degrees * 3.14159265358979323846 / 180.0;
    char camera[160];
    std::snprintf(camera, sizeof camera, "[camera]\nposition = [%.7f, 0.0, %.7f]\n",
                  2.5 * std::sin(a), 2.5 * std::cos(a));
    return std::string(camera) + "target = [0.0, 0.0, 0.0]\nfov = 60\n" + kLight +
           "[[mesh]]\nshape = \"plane\"\nrotate = [90.0, 0.0, 0.0]\n"
           "[mesh.material]\nfilter = \"" +
           filter + "\"\ntexture = \"" + asset("rockwall/rockwall.jpg", "baked:uv-grid") + "\"\n" +
           kOutput;
}

// `technique` and its extra material lines on the peer's floor, framed as the peer frames it
// (parallaxmapping.cpp at 9c8e787): its plane.gltf is a 10x10 quad with uv 0..1, drawn with
// model = scale(0.2), so 2x2 in the world, and its first-person camera at (0, 1.25, -1.5) turned
// -45 degrees about x (no flipY: through Vulkan's y-down clip space the picture of an eye 1.25
// above the plane and 1.5 back from its centre, looking 45 degrees down), fov 60. The quad
// covers 38 % of a 1280x720 screen (BM_PeerFrameAblation prints the share it measures), with
// the background above and beside it. The 10x10 floor seen from above its centre
// (FloorFraming::FullScreen), what texel-bench-peer rendered before, covers all of it: 2.6x
// the peer's shaded pixels.
std::string floorScene(const std::string& technique, const std::string& extra,
                       bench::FloorFraming framing = bench::FloorFraming::Peer) {
    const std::string wall = "castell_wall/castell_wall_gk_v01_";
    const bool peer = framing == bench::FloorFraming::Peer;
    return std::string(
               peer ? "[camera]\nposition = [0.0, 1.25, 1.5]\ntarget = [0.0, 0.0, 0.25]\n"
                    : "[camera]\nposition = [0.0, 1.25, 0.0]\ntarget = [0.0, 0.0, -1.25]\n") +
           "fov = 60\n" + kLight + "[[mesh]]\nshape = \"plane\"\n" +
           (peer ? "" : "scale = [5.0, 1.0, 5.0]\n") + "[mesh.material]\n" + "technique = \"" +
           technique + "\"\ntexture = \"" + asset(wall + "cc.jpg", "baked:uv-grid") + "\"\n" +
           extra + kOutput;
}

// The peer's texturecubemap (default object): a skybox of a 6-face cube map and a mirror sphere
// of radius 1, 4 in front of a fov-60 camera, reflecting it (texel: the environment's background
// pass and technique envmap, cube lookup). The peer's cube is 1024^2 a face, irrlicht's 512^2.
std::string cubemapScene() {
    return std::string("[camera]\nposition = [0.0, 0.0, 4.0]\ntarget = [0.0, 0.0, 0.0]\n"
                       "fov = 60\n[environment]\nfaces_from = \"") +
           (assetsFolder() / "cubemap_irrlicht" / "irrlicht2_").string() +
           "\"\n[[mesh]]\nshape = \"sphere\"\n[mesh.material]\ntechnique = \"envmap\"\n" +
           kOutput;
}

struct PeerCase {
    std::string label;
    std::string peerConfig; // the row of build_and_time.sh's results
    double peerMs;          // ../shared/LAVAPIPE.md, "A peer on the same stack"
    std::string scene;
};

// castell_wall's normal map, or the derived one without ../shared/assets.
std::string normalMapLines() {
    const std::string nm = asset("castell_wall/castell_wall_gk_v01_nm.jpg", "derived");
    // castell_wall's map has green down the image (tests/conformance/normal_assets_test.cpp).
    return "normal_map = \"" + nm + "\"\n" +
           (nm == "derived" ? "" : "normal_green = \"directx\"\n");
}

// pom's material lines on the peer's floor: castell_wall's height (as deep as the peer's relief:
// heightScale 0.1 of the uv range, 0.2 object units on the 2x2 plane) and normal map, `steps`
// and `minSteps` layers, `refine` false-position steps, `maxStart`: pom_accel = "max".
std::string pomLines(int steps, int minSteps, int refine, bool maxStart = false) {
    const std::string height =
        "height = \"" + asset("castell_wall/castell_wall_gk_v01_hm.jpg", "sine") + "\"\n";
    return height + normalMapLines() +
           "height_scale = 0.2\nparallax_steps = " + std::to_string(steps) +
           "\nparallax_min_steps = " + std::to_string(minSteps) +
           "\npom_refine = " + std::to_string(refine) + "\n" +
           (maxStart ? "pom_accel = \"max\"\n" : "");
}

std::vector<PeerCase> cases() {
    const std::string wall = "castell_wall/castell_wall_gk_v01_";
    const std::string normalMap = normalMapLines();
    // The peer's relief is heightScale = 0.1 of the uv range deep (parallax.frag: the uv offset
    // is V.xy / V.z * heightScale * depth): on the built-in 2x2 plane (uv 0..1 over 2 object
    // units) 0.2 object units.
    const std::string height =
        "height = \"" + asset(wall + "hm.jpg", "sine") + "\"\nheight_scale = 0.2\n";
    std::vector<PeerCase> list = {
        {"textured lit quad (texture)", "texture", 5.67, quadScene()},
        {"normal mapping (parallaxmapping 1)", "parallaxmapping/1-normal-mapping", 10.83,
         floorScene("normal", normalMap)},
        {"POM 48 layers (parallaxmapping 4)", "parallaxmapping/4-POM(default)", 29.97,
         floorScene("pom", pomLines(48, 48, 0))},
        // Fewer steps at the same error (ParallaxAssets: "pom 16+2"): a third of the
        // layers, then two false-position steps on the float field.
        {"POM 16 layers + 2 false-position steps", "parallaxmapping/4-POM(default)", 29.97,
         floorScene("pom", pomLines(16, 16, 2))},
        // The same searches from the last layer above the field's max-mip bound along the ray
        // (pom_accel = "max"): the same hits (ParallaxMinified, ParallaxAssets), fewer taps.
        {"POM 48 layers, max-mip start", "parallaxmapping/4-POM(default)", 29.97,
         floorScene("pom", pomLines(48, 48, 0, true))},
        // texel's answer to the peer's 48 layers: 16 at grazing down to 8 seen along the normal
        // (mix by |cos view|), then two false-position steps; as accurate as the 48 layers
        // (ParallaxAssets "pom 16..8+2", asserted; ParallaxMinified prints it) at about half
        // their time (BM_PeerPomAblation; the max-mip start does not pay at this few layers).
        {"POM 16..8 layers + 2 false-position steps (texel's answer)",
         "parallaxmapping/4-POM(default)", 29.97, floorScene("pom", pomLines(16, 8, 2))},
        // Beyond the peer: relief's quadtree search on the same floor, which meets the level-0
        // field exactly (ParallaxAssets: within 0.001 texel of the exact trace), against the
        // peer's POM.
        {"relief + quadtree (beyond the peer's POM)", "parallaxmapping/4-POM(default)", 29.97,
         floorScene("relief", height + normalMap + "relief_accel = \"quadtree\"\n")},
    };
    // The cube map's faces have no built-in stand-in: the case needs ../shared/assets.
    if (std::filesystem::exists(assetsFolder() / "cubemap_irrlicht"))
        list.push_back({"skybox + mirror sphere (texturecubemap)", "texturecubemap/sphere(default)",
                        27.4, cubemapScene()});
    return list;
}

// TEXEL_PEER_CASES=REGEX keeps only the cases whose label it finds, so one case can be timed in
// a short run beside the peer's (tools/bench/peer_pairs.sh alternates the two).
std::vector<PeerCase> selectedCases() {
    std::vector<PeerCase> list = cases();
    if (const char* pattern = std::getenv("TEXEL_PEER_CASES")) {
        const std::regex keep(pattern);
        std::erase_if(list, [&](const PeerCase& c) { return !std::regex_search(c.label, keep); });
    }
    return list;
}

// The peer's median ms for `config` from TEXEL_PEER_RESULTS, or `fallback`.
double peerMs(const std::string& config, double fallback, std::string& source) {
    const char* path = std::getenv("TEXEL_PEER_RESULTS");
    source = "../shared/LAVAPIPE.md";
    if (!path) return fallback;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string name, ms;
        if (std::getline(fields, name, '\t') && std::getline(fields, ms, '\t') && name == config) {
            source = path;
            return std::stod(ms);
        }
    }
    return fallback;
}

void BM_Peer(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> frames;
    for (const PeerCase& c : selectedCases())
        for (const bool direct : {true, false}) {
            // Direct: texel-render's path for a PNG, straight into the display format; else
            // HDR then the tonemap pass (EXR output, the viewer).
            renderers.push_back(
                bench::renderer(loadSceneText(c.scene, "peer_bench", "."), false, direct));
            FrameRenderer& r = *renderers.back();
            frames.push_back({c.label + (direct ? "" : " hdr"), [&r] {
                                  RenderRequest request;
                                  request.timings = true;
                                  return bench::totalMs(r.render(request).timings);
                              }});
        }
    bench::runCases(state, frames);
}

BENCHMARK(BM_Peer)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);

void printTable() {
    const std::vector<PeerCase> ran = selectedCases();
    if (ran.empty() || !bench::ran(ran.front().label)) return; // not run (--benchmark_filter)
    std::printf("\n| the same work, 1280x720 | peer ms (with present) | texel GPU ms | texel / peer "
                "| texel HDR + tonemap ms | / peer |\n|---|---|---|---|---|---|\n");
    std::string source, fromFile;
    for (const PeerCase& c : ran) {
        const double peer = peerMs(c.peerConfig, c.peerMs, source);
        if (source != "../shared/LAVAPIPE.md") fromFile = source;
        const double texel = median(c.label), hdr = median(c.label + " hdr");
        std::printf("| %s | %.2f | %.2f | %.2fx | %.2f | %.2fx |\n", c.label.c_str(), peer, texel,
                    texel / peer, hdr, hdr / peer);
    }
    // Rows the results file has no figure for fall back to ../shared/LAVAPIPE.md's.
    std::printf("\npeer figures from %s\n",
                fromFile.empty()
                    ? "../shared/LAVAPIPE.md"
                    : (fromFile + " where it has the row, else ../shared/LAVAPIPE.md").c_str());
}

// TEXEL_PEER_SCENES=DIR: each case's scene as DIR/NN.toml (its label on the first line), so
// texel-view can time the same frame in a window, present included, as the peer is timed.
void writeSceneFiles(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    int n = 0;
    for (const PeerCase& c : cases()) {
        char name[16];
        std::snprintf(name, sizeof name, "%02d.toml", n++);
        std::ofstream(dir / name) << "# " << c.label << " (peer: " << c.peerConfig << ")\n"
                                  << c.scene;
        std::printf("%s: %s\n", (dir / name).c_str(), c.label.c_str());
    }
}

} // namespace

std::string bench::peerQuadScene(double degrees, const std::string& filter) {
    return quadScene(degrees, filter);
}
std::string bench::peerFloorScene(const std::string& technique, const std::string& extra,
                                  FloorFraming framing) {
    return floorScene(technique, extra, framing);
}
std::string bench::peerNormalFloorScene(FloorFraming framing) {
    return floorScene("normal", normalMapLines(), framing);
}
std::string bench::peerPomFloorScene(int steps, int minSteps, int refine, bool maxStart) {
    return floorScene("pom", pomLines(steps, minSteps, refine, maxStart));
}

} // namespace texel

int main(int argc, char** argv) {
    if (const char* dir = std::getenv("TEXEL_PEER_SCENES")) {
        texel::writeSceneFiles(dir);
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTable();
    texel::bench::printNormalAblation();
    texel::bench::printPomAblation();
    texel::bench::printFrameAblation();
    texel::bench::printPomFraming();
    texel::bench::printQuadAblation();
    return 0;
}
