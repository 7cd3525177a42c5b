#pragma once
// Triangles of a region bounded by loops (passes/decal/outline_trace.h): outer boundaries
// counter-clockwise, holes clockwise, none crossing. Each hole is joined to the boundary around
// it by a bridge (two coincident edges), which makes one weakly simple polygon per outer
// boundary, and that is cut into triangles by ear clipping (both after Eberly, "Triangulation
// by Ear Clipping", 2002). The triangles do not overlap and cover the region: their areas sum
// to the sum of the loops' signed areas.
#include "passes/decal/outline_trace.h"

#include <array>
#include <vector>

namespace texel {

using Triangle2 = std::array<glm::vec2, 3>; // counter-clockwise

std::vector<Triangle2> triangulateRegion(const std::vector<Loop>& loops);

// Even-odd inside test of the region (for tests and for assigning holes).
bool insideRegion(const std::vector<Loop>& loops, glm::vec2 p);

} // namespace texel
