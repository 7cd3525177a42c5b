#pragma once
// The peer's scenes of texel-bench-peer (peer_bench.cpp), for its other benchmarks.
#include <string>

namespace texel::bench {

// The peer's floor (parallaxmapping's 10x10 plane from 1.25 up at 45 degrees, fov 60) drawn by
// `technique` with castell_wall's colour and the material lines `extra`.
std::string peerFloorScene(const std::string& technique, const std::string& extra);
// The floor of parallaxmapping mode 1: technique normal with castell_wall's normal map.
std::string peerNormalFloorScene();
// BM_PeerNormalAblation's table (peer_normal_ablation.cpp), when it ran.
void printNormalAblation();

} // namespace texel::bench
