#pragma once
// Shared by texel-bench-envmap's files (envmap_bench.cpp, envmap_ablation.cpp).
#include <string>

namespace texel::bench {

// The environment alone behind an empty scene at 1280x720 (`environment` false: the same
// scene without it, its clear).
std::string envmapBackgroundScene(bool environment);
// texel-bench-techniques' floor, sphere and torus with the environment (not drawn behind).
std::string envmapMeshScene();
// The ablation tables of the cases that ran (envmap_ablation.cpp).
void printEnvmapAblations();

} // namespace texel::bench
