#pragma once
// The peer's scenes of texel-bench-peer (peer_bench.cpp), for its other benchmarks.
#include <string>

namespace texel::bench {

// The peer's floor (parallaxmapping's 10x10 plane from 1.25 up at 45 degrees, fov 60) drawn by
// `technique` with castell_wall's colour and the material lines `extra`.
std::string peerFloorScene(const std::string& technique, const std::string& extra);
// The floor of parallaxmapping mode 1: technique normal with castell_wall's normal map.
std::string peerNormalFloorScene();
// The floor of parallaxmapping mode 4: pom through castell_wall's height map (height_scale
// 0.05) with `steps`, `minSteps` layers and `refine` false-position steps, shaded by its normal
// map; `maxStart`: pom_accel = "max".
std::string peerPomFloorScene(int steps, int minSteps, int refine, bool maxStart = false);
// BM_PeerNormalAblation's table (peer_normal_ablation.cpp), when it ran.
void printNormalAblation();
// BM_PeerPomAblation's table (peer_pom_ablation.cpp), when it ran.
void printPomAblation();

} // namespace texel::bench
