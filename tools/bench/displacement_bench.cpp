// Displacement on lavapipe (issue 9): the displacement-plane scene at 1280x720.
//  1. adaptive tessellation (levels from edge length or from screen-space error) vs uniform
//     level 64 on the same plane: GPU time and image error against a very dense reference
//     (the vertex path on a 2048^2 grid);
//  2. tessellation cost as the target shrinks;
//  3. triangles per second (uniform levels with culling off, where the count is exact);
//  4. the frame (with its shadow map) by forward, bump, tessellated and vertex displacement.
// GPU time = the sum of the frame's timestamps (a command buffer's total is right on lavapipe,
// LAVAPIPE.md); each case renders once per round, rounds interleave the cases (machine load
// hits them alike), the median of the rounds is printed.
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace texel;

namespace {

struct Case {
    std::string name;
    std::vector<std::string> sets;
    double triangles = 0; // exact count, when known
    std::unique_ptr<FrameRenderer> renderer;
    std::vector<double> ms;
    ImageData image;
    std::string text; // the scene; empty = displacement-plane as built in
};

// displacement-plane drawn by another technique: its keys that technique does not take go.
std::string sceneFor(const std::string& technique) {
    std::string text(builtinSceneText("displacement-plane")), out;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        start = end + 1;
        if (line.rfind("tess_", 0) == 0) continue;
        if (technique == "forward" && line.rfind("height", 0) == 0) continue;
        if (line.rfind("technique = ", 0) == 0) line = "technique = \"" + technique + "\"";
        out += line + "\n";
    }
    return out;
}

double gpuMs(const std::vector<PassTiming>& timings) {
    double sum = 0;
    for (const PassTiming& t : timings)
        sum += t.ms;
    return sum;
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// RMSE of the 8-bit display images' RGB, in [0, 1].
double rmse(const ImageData& a, const ImageData& b) {
    const uint8_t* p = a.data<uint8_t>();
    const uint8_t* q = b.data<uint8_t>();
    double sum = 0;
    const size_t n = size_t(a.width) * a.height;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = (double(p[4 * i + c]) - double(q[4 * i + c])) / 255.0;
            sum += d * d;
        }
    return std::sqrt(sum / double(3 * n));
}

void run(Context& ctx, Allocator& allocator, std::vector<Case>& cases, int rounds,
         bool firstUntimed = false) {
    for (Case& c : cases) {
        if (firstUntimed && &c != &cases.front() && cases.front().renderer)
            cases.front().renderer.reset(); // the reference is drawn once, not timed
        std::vector<std::string> sets = {"output.width=1280", "output.height=720"};
        sets.insert(sets.end(), c.sets.begin(), c.sets.end());
        const Scene scene = c.text.empty() ? loadScene("displacement-plane", sets)
                                           : loadSceneText(c.text, "displacement bench", ".", sets);
        c.renderer = std::make_unique<FrameRenderer>(ctx, allocator, scene);
        c.image = c.renderer->render({}).display; // warm-up, and the picture
        std::fprintf(stderr, "  prepared: %s\n", c.name.c_str());
    }
    for (int r = 0; r < rounds; ++r)
        for (Case& c : cases) {
            if (firstUntimed && &c == &cases.front()) continue;
            RenderRequest request;
            request.timings = true;
            c.ms.push_back(gpuMs(c.renderer->render(request).timings));
            std::fprintf(stderr, "  round %d: %s %.1f ms\n", r, c.name.c_str(), c.ms.back());
        }
    for (Case& c : cases)
        c.renderer.reset();
}

} // namespace

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 5;
    Context ctx;
    Allocator allocator(ctx);
    const std::vector<std::string> noShadow = {"light.0.shadow=false"};
    auto with = [&](std::vector<std::string> a, std::vector<std::string> b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };

    // 1 + 2 + 3: tessellation alone (no shadow map), 16 x 16 patches unless named.
    std::vector<Case> tess;
    Case reference{
        "reference: vertex path, 2048^2 grid",
        with(noShadow, {"material.displacement_path=vertex", "material.vertex_grid=2048"}),
        2.0 * 2048 * 2048};
    tess.push_back(std::move(reference));
    // The baselines: uniform level 64 on the adaptive cases' own 16 x 16 patches (2.1 M
    // triangles before culling), and on 4 x 4 patches (131 k), the earlier baseline.
    const std::string four = "material.tess_patches=4";
    const std::string noCull = "material.displacement_cull=false";
    tess.push_back(
        {"uniform level 64, 16x16 patches", with(noShadow, {"material.tess_uniform_level=64"})});
    tess.push_back({"uniform level 64, 4x4 patches",
                    with(noShadow, {four, "material.tess_uniform_level=64"})});
    tess.push_back({"uniform level 64, 8x8 patches",
                    with(noShadow, {"material.tess_patches=8", "material.tess_uniform_level=64"})});
    // Exact triangle counts (no culling; fractional odd spacing draws level 64 as 63).
    tess.push_back({"uniform level 64, 4x4 patches, no culling",
                    with(noShadow, {four, "material.tess_uniform_level=64", noCull}),
                    16.0 * 2 * 63 * 63});
    tess.push_back({"uniform level 31, 16x16 patches, no culling",
                    with(noShadow, {"material.tess_uniform_level=31", noCull}),
                    256.0 * 2 * 31 * 31});
    tess.push_back({"uniform level 15, 16x16 patches, no culling",
                    with(noShadow, {"material.tess_uniform_level=15", noCull}),
                    256.0 * 2 * 15 * 15});
    // The frame without tessellation work to speak of: its fixed cost.
    tess.push_back({"uniform level 1, 16x16 patches, no culling",
                    with(noShadow, {"material.tess_uniform_level=1", noCull}), 256.0 * 2});
    for (const char* px : {"1", "2", "3", "4", "6", "8", "16", "32"})
        tess.push_back({std::string("edge length ") + px + " px",
                        with(noShadow, {std::string("material.tess_edge_pixels=") + px})});
    for (const char* px : {"0.02", "0.05", "0.1", "0.25", "0.5", "1"})
        tess.push_back({std::string("screen error ") + px + " px",
                        with(noShadow, {std::string("material.tess_error_pixels=") + px})});
    tess.push_back(
        {"vertex path, 512^2 grid",
         with(noShadow, {"material.displacement_path=vertex", "material.vertex_grid=512"}),
         2.0 * 512 * 512});
    run(ctx, allocator, tess, rounds, true);
    const double uniform16 = median(tess[1].ms), uniform4 = median(tess[2].ms);
    // The frame's cost without tessellation to speak of (clear, tonemap, readback).
    double fixedMs = 0;
    for (const Case& c : tess)
        if (c.name.rfind("uniform level 1,", 0) == 0) fixedMs = median(c.ms);
    const double error16 = rmse(tess[1].image, tess[0].image);
    const double error4 = rmse(tess[2].image, tess[0].image);
    std::printf("\n1280x720, displacement-plane without its shadow map; %d rounds, medians; "
                "error = RMSE vs the reference\n",
                rounds);
    std::printf("| case | GPU ms | above level 1 | / uniform 64 (16x16) | / uniform 64 (4x4) | "
                "RMSE | RMSE / uniform 64 (16x16) | RMSE / uniform 64 (4x4) | M triangles/s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const Case& c : tess) {
        const double e = rmse(c.image, tess[0].image);
        if (c.ms.empty()) {
            std::printf("| %s | (drawn once, not timed) | | | | 0 | | | |\n", c.name.c_str());
            continue;
        }
        const double ms = median(c.ms);
        char tri[32] = "";
        if (c.triangles > 0) std::snprintf(tri, sizeof tri, "%.2f", c.triangles / ms / 1000.0);
        std::printf("| %s | %.1f | %.1f | %.3f | %.3f | %.4f | %.2f | %.2f | %s |\n",
                    c.name.c_str(), ms, ms - fixedMs, ms / uniform16, ms / uniform4, e, e / error16,
                    e / error4, tri);
    }

    // 4: the whole frame, with the scene's shadow map.
    std::vector<Case> frame;
    frame.push_back({"forward", {}});
    frame.back().text = sceneFor("forward");
    frame.push_back({"bump", {}});
    frame.back().text = sceneFor("bump");
    frame.push_back({"displacement, tessellation (8 px)", {}});
    frame.push_back({"displacement, vertex (256^2 grid)", {"material.displacement_path=vertex"}});
    frame.push_back({"displacement, vertex (1024^2 grid)",
                     {"material.displacement_path=vertex", "material.vertex_grid=1024"}});
    run(ctx, allocator, frame, rounds);
    const double forward = median(frame[0].ms);
    std::printf("\n1280x720, displacement-plane with its shadow map (2048^2); %d rounds, medians\n",
                rounds);
    std::printf("| technique | GPU ms | / forward |\n|---|---|---|\n");
    for (const Case& c : frame)
        std::printf("| %s | %.1f | %.2f |\n", c.name.c_str(), median(c.ms), median(c.ms) / forward);
    return 0;
}
