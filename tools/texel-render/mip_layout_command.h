#pragma once
// `texel-render mip-layout IN -o OUT [--style williams|pyramid] [--levels DIR] [--filter
// box|lanczos]`: the lecture's storage representation of a mip chain, from the chain the GPU
// generates (passes/mipgen). See README "Mipmaps" and docs/antialiasing.md.
//
// williams (Williams 1983, "Pyramidal Parametrics"): an image twice the input's size; level m
//   (w_m x h_m) has its R channel at (ox, oy), G at (ox + w_m, oy), B at (ox, oy + h_m), each
//   shown in its own colour (R as (r,0,0), ...), and level m+1 starts at (ox + w_m, oy + h_m):
//   the fourth quadrant, recursively. Level 0 at (0, 0). Unused texels are opaque black. Size
//   2w x 2h for a square input (a non-square one overhangs by its 1-texel levels: 32x16 -> 64x33).
// pyramid: the levels side by side, top-aligned, level 0 at x = 0 (RGBA; unused = transparent).
// --levels DIR: every generated level as DIR/level_00.png, level_01.png, ... (EXR for float
//   input: .exr / .hdr files, generated as RGBA32F).
// 8-bit input is a colour map: RGBA8 sRGB, filtered in linear light.
#include "tools/texel-render/mip_layout_plan.h"

namespace texel {

// Runs `texel-render mip-layout ...` (argv[1] == "mip-layout"); returns the exit code:
// 0, 2 for bad input or usage (one line on stderr, no output written), 1 otherwise.
int mipLayoutMain(int argc, char** argv);

} // namespace texel
