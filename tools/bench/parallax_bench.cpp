// texel-bench-parallax: the frame time of each parallax method as a ratio to plain normal
// mapping (the normal map derived from the same height image) measured in the same run, at
// 1280x720, near the normal (20 degrees) and grazing (70 degrees), how pom and relief grow
// with their step counts, and relief's quadtree search (relief_accel = "quadtree") as a ratio to
// plain relief at its default settings, on rockwall and on the sparse box field (BENCHMARKS.md,
// "Parallax and relief mapping").
//
// The scene is one large floor filling the whole view at both angles (fragment cost only),
// rockwall's colour and 256^2 height map (a built-in sine field without ../shared/assets;
// TEXEL_ASSETS overrides its path), one directional light, no shadows. Cases run in turn, one
// frame each per iteration, so load from other processes hits them alike.
#include "engine/core/assets_folder.h"
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"

#include <cmath>
#include <filesystem>

namespace texel {
namespace {

using bench::Case;
using bench::median;

std::string sceneText(double degrees) {
    const double a = degrees * 3.14159265358979323846 / 180.0;
    const bool rock = std::filesystem::exists(assetsFolder() / "rockwall");
    const std::string texture =
        rock ? (assetsFolder() / "rockwall" / "rockwall.jpg").string() : std::string("baked:uv-grid");
    const std::string height =
        rock ? (assetsFolder() / "rockwall" / "rockwall_height.bmp").string() : std::string("sine");
    char camera[160];
    std::snprintf(camera, sizeof camera, "position = [0.0, %.6f, %.6f]\n", 1.5 * std::cos(a),
                  1.5 * std::sin(a));
    return std::string("[camera]\n") + camera +
           "target = [0.0, 0.0, 0.0]\nfov = 30\n[[light]]\ntype = \"directional\"\n"
           "direction = [-0.6, -0.7, -0.4]\n[[mesh]]\nshape = \"plane\"\n"
           "scale = [10.0, 1.0, 10.0]\n[mesh.material]\ntexture = \"" +
           texture + "\"\nheight = \"" + height +
           "\"\nuv_scale = [10.0, 10.0]\nheight_scale = 0.08\nheight_bias = -1.0\n"
           "[output]\nwidth = 1280\nheight = 720\n";
}

struct Method {
    std::string label;
    std::vector<std::string> sets;
};

// `normal` first: the baseline.
std::vector<Method> methods() {
    return {
        {"normal (derived map)", {"technique=normal"}},
        {"parallax", {"technique=parallax"}},
        {"parallax-limited", {"technique=parallax-limited"}},
        {"steep (32 layers)", {"technique=steep"}},
        {"pom (8..32 layers)", {"technique=pom"}},
        {"pom (4..16)",
         {"technique=pom", "material.parallax_steps=16", "material.parallax_min_steps=4"}},
        {"pom (16..64)",
         {"technique=pom", "material.parallax_steps=64", "material.parallax_min_steps=16"}},
        {"relief (24 + 6)", {"technique=relief"}},
        {"relief (12 + 6)", {"technique=relief", "material.parallax_steps=12"}},
        {"relief (48 + 8)",
         {"technique=relief", "material.parallax_steps=48", "material.relief_refine=8"}},
        {"relief quadtree", {"technique=relief", "material.relief_accel=quadtree"}},
        // Relief without its searches (one layer, no halving): what any search is added to.
        {"relief (1 + 0): no search",
         {"technique=relief", "material.parallax_steps=1", "material.relief_refine=0"}},
        // A sparse field: box's raised squares cover a quarter of each tile, the rest is the
        // slab's bottom, which relief's layers walk down to and the quadtree skips.
        {"relief (24 + 6), box field", {"technique=relief", "material.height=box"}},
        {"relief quadtree, box field",
         {"technique=relief", "material.relief_accel=quadtree", "material.height=box"}},
    };
}

const double kAngles[] = {20.0, 70.0};

std::string key(const Method& m, double degrees) {
    return m.label + " @" + std::to_string(int(degrees));
}

void BM_Parallax(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<Case> cases;
    for (double degrees : kAngles)
        for (const Method& m : methods()) {
            const Scene scene = loadSceneText(sceneText(degrees), "parallax_bench", ".", m.sets);
            renderers.push_back(bench::renderer(scene));
            FrameRenderer& r = *renderers.back();
            cases.push_back({key(m, degrees), [&r] { return bench::timedFrame(r); }});
        }
    bench::runCases(state, cases);
}

BENCHMARK(BM_Parallax)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);

void printTable() {
    std::printf("\n| method, 1280x720 (%s) | 20 deg ms | / normal | 70 deg ms | / normal |\n"
                "|---|---|---|---|---|\n",
                std::filesystem::exists(assetsFolder() / "rockwall") ? "rockwall height" : "sine");
    const double base20 = median(key(methods()[0], 20)), base70 = median(key(methods()[0], 70));
    for (const Method& m : methods()) {
        const double a = median(key(m, 20)), b = median(key(m, 70));
        std::printf("| %s | %.2f | %.2fx | %.2f | %.2fx |\n", m.label.c_str(), a, a / base20, b,
                    b / base70);
    }
    // The accelerated search against plain relief at its defaults, in the same run.
    const std::vector<Method> all = methods();
    for (size_t q : {size_t(10), all.size() - 1}) {
        const Method& quadtree = all[q];
        const Method& relief = all[q == 10 ? 7 : q - 1];
        std::printf("\n%s / %s: %.2fx at 20 deg, %.2fx at 70 deg", quadtree.label.c_str(),
                    relief.label.c_str(), median(key(quadtree, 20)) / median(key(relief, 20)),
                    median(key(quadtree, 70)) / median(key(relief, 70)));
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
