#pragma once
// The peer's scenes of texel-bench-peer (peer_bench.cpp), for its other benchmarks.
#include <string>

namespace texel::bench {

// How the floor of parallaxmapping is seen. Peer: as the peer frames it, its 2x2 plane from 1.25
// up and 1.5 back at 45 degrees, fov 60 (38 % of the screen); FullScreen: the 10x10 floor seen
// from above its centre that texel-bench-peer rendered before (the whole screen), kept for
// BM_PeerFrameAblation's comparison.
enum class FloorFraming { Peer, FullScreen };

// The peer's texture sample: its lit 2x2 quad 2.5 from the camera, seen turned by `degrees` (the
// peer's 15; 0 facing the camera), rockwall's colour through the material filter `filter`.
std::string peerQuadScene(double degrees = 15.0, const std::string& filter = "anisotropic");
// The peer's floor (parallaxmapping's plane) drawn by `technique` with castell_wall's colour and
// the material lines `extra`.
std::string peerFloorScene(const std::string& technique, const std::string& extra,
                           FloorFraming framing = FloorFraming::Peer);
// The floor of parallaxmapping mode 1: technique normal with castell_wall's normal map.
std::string peerNormalFloorScene(FloorFraming framing = FloorFraming::Peer);
// The floor of parallaxmapping mode 4: pom through castell_wall's height map (as deep as the
// peer's relief) with `steps`, `minSteps` layers and `refine` false-position steps, shaded by its
// normal map; `maxStart`: pom_accel = "max".
std::string peerPomFloorScene(int steps, int minSteps, int refine, bool maxStart = false);
// BM_PeerNormalAblation's table (peer_normal_ablation.cpp), when it ran.
void printNormalAblation();
// BM_PeerPomAblation's table (peer_pom_ablation.cpp), when it ran.
void printPomAblation();
// BM_PeerFrameAblation's table (peer_frame_ablation.cpp), when it ran.
void printFrameAblation();
// BM_PeerQuadAblation's table (peer_quad_ablation.cpp), when it ran.
void printQuadAblation();
// BM_PeerPomFraming's table (peer_frame_ablation.cpp), when it ran.
void printPomFraming();

} // namespace texel::bench
