#pragma once
// Tracing a pattern's outline ([[decal]] outline = "traced", docs/scene.md): the region where
// its alpha exceeds a threshold, as closed polygons in the decal's (s, t) square, concave, in
// several pieces and with holes, then simplified within a tolerance in texels.
//
// The alpha is a grid of samples at texel centres ((i + 1/2) / width, (j + 1/2) / height), row
// 0 at t = 0, read between them bilinearly and clamped to the edge texels up to the square's
// border -- the way the GPU samples the pattern image (linear filter, clamp to edge) -- and 0
// outside the square. Marching squares (Lorensen and Cline 1987, in 2-D) finds where that
// interpolant crosses the threshold along every grid edge, exactly, and joins the crossings with
// straight segments inside each cell (a saddle cell is split by its centre value, the mean of
// its corners); Douglas and Peucker (1973) then drops vertices closer than the tolerance to the
// simplified line.
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace texel {

// Alpha samples of a pattern, row-major, width x height, at texel centres.
struct AlphaGrid {
    uint32_t width = 0, height = 0;
    std::vector<float> values;
    float at(uint32_t x, uint32_t y) const { return values[size_t(y) * width + x]; }
};

// A closed polygon (the last vertex joins the first). Traced loops keep the region on their
// left: outer boundaries counter-clockwise in (s, t), holes clockwise.
using Loop = std::vector<glm::vec2>;

// The loops where alpha > threshold; every loop simple, no two crossing. The boundary's
// crossings of the grid's edges (the traced vertices) are held sparsely, in O(crossings) memory
// (a dense table of the grid's edges was 4 GiB at 16384^2); more than maxVertices of them is
// an InputError ("... has more than N vertices"), found while the grid is scanned, before any
// loop is followed.
std::vector<Loop> traceOutline(const AlphaGrid& alpha, float threshold,
                               size_t maxVertices = SIZE_MAX);

// Each loop simplified (Douglas-Peucker) so that no dropped vertex is farther than `tolerance`
// texels (of a width x height grid over the square) from the simplified loop; a loop that would
// collapse below 3 vertices or cross another loop or itself keeps its traced vertices instead.
std::vector<Loop> simplifyOutline(const std::vector<Loop>& loops, float tolerance, uint32_t width,
                                  uint32_t height);

// The signed area of a loop (positive counter-clockwise).
double signedArea(const Loop& loop);

} // namespace texel
