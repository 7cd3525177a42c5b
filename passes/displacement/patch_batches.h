#pragma once
// How many tessellated patches one draw may carry. lavapipe runs tessellation in Mesa's draw
// module, whose evaluation stage numbers the vertices it generates with 16-bit indices
// (draw_tess.c: `uint16_t *elts`, `elts[i] = vert_start + index`, vert_start counting every
// domain point of the patches before it in the same run). A run is at most one draw (one
// instance; the front end may split it further), so a draw whose patches generate more than
// 65 536 domain points in total wraps the indices: its later triangles join vertices of
// earlier patches (long flat sheets, missing patches). Measured on Mesa 22.3: 16 patches at
// level 63 (4096 points each, 65 536 in all) draw right, 17 or 25 do not, and 25 patches at
// level 45 (2116 points each, 52 900) do (tests/conformance/displacement_test.cpp).
//
// The control shader picks the levels on the GPU, so the split uses an upper bound: every
// patch at the largest level it can be given. Draws are consecutive ranges of patch indices
// (the patch's index is the draw's firstVertex plus its own: patch.vert.glsl).
//
// Draws are kept far below that limit, because lavapipe tessellates much faster in small
// draws. Measured at 1280x720 (displacement-plane, 3 interleaved rounds, load ~10 on 2
// cores): 4 x 4 patches at level 63 in 1 draw 1245-1387 ms, in draws of at most 16 384 points
// 435-567 ms, 8192 401-542 ms, 4096 (a patch a draw) 268-307 ms; the 2 px edge target
// 2556-3004, 1072-1624, 786-1164 and 929-1211 ms. Why was not pinned down (each draw's
// evaluation run builds all its vertices before they are drawn, and 65 536 of them do not
// stay in cache: a guess).
#include <cstdint>
#include <vector>

namespace texel {

// Domain points lavapipe's evaluation run can number in one draw (16-bit indices).
constexpr uint32_t kTessIndexLimit = 65536;
// Domain points the technique puts in one draw at most (see above: faster than the limit).
constexpr uint32_t kTessPointsPerDraw = 4096;
static_assert(kTessPointsPerDraw <= kTessIndexLimit);

enum class TessSpacing { Equal, FractionalOdd, FractionalEven };

// Most segments an edge gets at a level <= `level` (the Vulkan spec's tessellator spacing:
// equal clamps to [1, max] and rounds up; fractional odd clamps to [1, max - 1] and rounds up
// to an odd integer; fractional even clamps to [2, max] and rounds up to an even one).
uint32_t tessSegmentBound(float level, TessSpacing spacing, uint32_t deviceMaxLevel);

// Most domain points of one quad patch with every level <= `level`: (n + 1)^2 for n segments
// per side (the (n - 1)^2 inside points and 4 n on the border).
uint32_t quadDomainPointBound(float level, TessSpacing spacing, uint32_t deviceMaxLevel);

struct PatchBatch {
    uint32_t first = 0, count = 0; // patch indices [first, first + count)
    auto operator<=>(const PatchBatch&) const = default;
};

// `patches` patches in consecutive draws of at most `pointsPerDraw / pointsPerPatch` patches
// each (at least one a draw, which stays within kTessIndexLimit: a quad patch has at most
// 65^2 points); none for no patches.
std::vector<PatchBatch> patchBatches(uint32_t patches, uint32_t pointsPerPatch,
                                     uint32_t pointsPerDraw = kTessPointsPerDraw);

} // namespace texel
