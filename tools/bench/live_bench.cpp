// texel-bench-live: what live changes (FrameRenderer::apply) cost against a frame of the same
// scene, measured in one run (the ratios are the result; machines here are noisy).
//
// The default scene at 1280x720 with light 0 casting a shadow. Each round renders a frame (GPU
// ms, the sum of its timestamps: on lavapipe only a command buffer's total is right) and makes
// every kind of change once, timing apply() by the wall clock:
//   value        mesh 1's colour (draw constants), the camera's fov, light 0's intensity, its
//                direction (the shadow map re-fitted), the exposure; then the next frame's GPU
//                time
//   pipeline     mesh 1's mapping and filter set to a combination no draw used before: the
//                forward pipeline is created during the change (per pipeline created)
//   cached       the same kind of change back to a combination prepared earlier: no pipeline
//   texture      mesh 2's texture to a baked image (first time: upload and mip chain) and back
//   technique    mesh 3 to facets and back to forward (the first move creates the instance)
// Medians over the rounds are printed as a table (BENCHMARKS.md, "Live changes").
#include "frame_cases.h"
#include "engine/scene/scene_loader.h"

#include <chrono>
#include <cstdio>

namespace texel {
namespace {

using Clock = std::chrono::steady_clock;
using bench::median;
using bench::samples;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// apply() timed, recorded under `key` (and its pipelines under "KEY pipelines").
void timedChange(FrameRenderer& r, const std::string& key, const std::vector<std::string>& c) {
    const auto t0 = Clock::now();
    const ChangeResult result = r.apply(c);
    samples()[key].push_back(msSince(t0));
    samples()[key + " pipelines"].push_back(double(result.pipelinesCreated));
    samples()[key + " uploads"].push_back(double(result.uploadGraphs));
}

int run(int rounds) {
    const Scene scene = loadScene("default", {"light.0.shadow=true"});
    auto r = bench::renderer(scene);
    std::vector<std::pair<std::string, std::string>> combos; // mapping, filter: new each round
    for (const char* m : {"planar", "cylindrical", "spherical", "cube", "triplanar", "uv"})
        for (const char* f : {"nearest", "bilinear", "anisotropic", "trilinear"})
            if (!(std::string(m) == "uv" && std::string(f) == "trilinear")) combos.push_back({m, f});
    bench::timedFrame(*r); // warm-up
    for (int i = 0; i < rounds; ++i) {
        samples()["frame"].push_back(bench::timedFrame(*r));
        const bool odd = i % 2;
        timedChange(*r, "value: material colour",
                    {std::string("mesh.1.material.color=") + (odd ? "[1,1,1]" : "[1,0.6,0.3]")});
        samples()["frame after a value change"].push_back(bench::timedFrame(*r));
        timedChange(*r, "value: camera fov", {std::string("camera.fov=") + (odd ? "45" : "40")});
        timedChange(*r, "value: light intensity",
                    {std::string("light.0.intensity=") + (odd ? "1" : "0.8")});
        timedChange(*r, "value: light direction (shadow re-plan)",
                    {std::string("light.0.direction=") +
                     (odd ? "[-0.4,-1.0,-0.6]" : "[-0.3,-1.0,-0.6]")});
        timedChange(*r, "value: exposure", {std::string("output.exposure=") + (odd ? "1" : "1.2")});
        const auto& [mapping, filter] = combos.at(size_t(i) % combos.size());
        timedChange(*r, "pipeline: mapping + filter, new",
                    {"mesh.1.material.mapping=" + mapping, "mesh.1.material.filter=" + filter});
        timedChange(*r, "pipeline: back to uv + trilinear, cached",
                    {"mesh.1.material.mapping=uv", "mesh.1.material.filter=trilinear"});
        timedChange(*r, "texture: baked image", {"mesh.2.material.texture=baked:stripes"});
        timedChange(*r, "texture: back to the function", {"mesh.2.material.texture=stripes"});
        timedChange(*r, "technique: to facets", {"mesh.3.material.technique=facets"});
        timedChange(*r, "technique: back to forward", {"mesh.3.material.technique=forward"});
    }
    const double frame = median("frame");
    std::printf("\nMedians of %d rounds, default scene 1280x720, light 0 shadowed\n\n", rounds);
    std::printf("frame: %.2f GPU ms; the frame right after a value change %.2f (%.3fx)\n\n",
                frame, median("frame after a value change"),
                median("frame after a value change") / frame);
    std::printf("| change (apply, wall) | median ms | / frame GPU ms | pipelines | upload graphs "
                "| first round: ms, pipelines, upload graphs |\n|---|---|---|---|---|---|\n");
    for (const char* key :
         {"value: material colour", "value: camera fov", "value: light intensity",
          "value: light direction (shadow re-plan)",
          "value: exposure", "pipeline: mapping + filter, new",
          "pipeline: back to uv + trilinear, cached", "texture: baked image",
          "texture: back to the function", "technique: to facets", "technique: back to forward"}) {
        const std::string k(key);
        std::printf("| %s | %.3f | %.4fx | %.0f | %.0f | %.2f, %.0f, %.0f |\n", key, median(k),
                    median(k) / frame, median(k + " pipelines"), median(k + " uploads"),
                    samples()[k].front(), samples()[k + " pipelines"].front(),
                    samples()[k + " uploads"].front());
    }
    return 0;
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 9;
    return texel::run(rounds > 0 ? rounds : 9);
}
