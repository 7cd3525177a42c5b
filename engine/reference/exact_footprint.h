#pragma once
// The lecture's exact texture filter on the CPU ("纹理反走样": map the pixel's four corners onto
// the surface and into texture space, then average all texels inside that quadrilateral,
// area-weighted), by exact polygon clipping against the texel squares: the reference that the
// forward pass's filters (nearest ... sat, and its slow `reference` mode) are measured against.
//
// A texture here is a periodic grid of texels, each a constant linear RGB value over its unit
// square [x, x+1] x [y, y+1] in texel coordinates (uv times the texels per uv unit); repeat
// wrapping is the periodicity, so a polygon may cover any number of periods.
#include "engine/core/image_data.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace texel::ref {

struct PeriodicTexels {
    uint32_t width = 0, height = 0;
    std::vector<glm::dvec3> texels; // row-major, linear RGB
    glm::dvec2 texelsPerUv{0};      // texel coordinate = uv * texelsPerUv

    const glm::dvec3& at(int64_t x, int64_t y) const {
        const int64_t w = width, h = height;
        return texels[size_t(((y % h) + h) % h) * width + size_t(((x % w) + w) % w)];
    }
};

// An 8-bit image's texels as linear RGB (sRGB images decoded per channel, linear ones / 255),
// texelsPerUv = (width, height).
PeriodicTexels texelsOfImage(const ImageData& image);
// The checker function texture (8 x 8 cells per uv unit, cell (0, 0) light) as a 2 x 2 grid of
// cells: texelsPerUv = (8, 8). Same colours as shaders/common/function_textures.glsl.
PeriodicTexels checkerTexels();

// Area of a simple polygon (shoelace, absolute value).
double polygonArea(std::span<const glm::dvec2> polygon);

// Mean of the texture over a convex polygon (texel coordinates, either orientation): each texel
// weighted by the exact area of its square inside the polygon. The polygon is cut into texel
// rows (Sutherland-Hodgman against y = j, y = j + 1); in each row the area left of x is a
// piecewise-quadratic function of x evaluated at every texel edge, so a row costs O(vertices +
// texels). Returns the texel under the first vertex for a polygon of zero area.
glm::dvec3 polygonAverage(const PeriodicTexels& texture, std::span<const glm::dvec2> polygon);

// Mean over the axis-aligned rectangle [lo, hi] (texel coordinates): what a summed-area table
// filter computes, for testing one.
glm::dvec3 boxAverage(const PeriodicTexels& texture, glm::dvec2 lo, glm::dvec2 hi);

} // namespace texel::ref
