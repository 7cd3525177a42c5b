#pragma once
// A planar mesh whose texture coordinates are one affine function of the position on its plane
// (a plane shape, a quad, a planar glTF or OBJ primitive mapped without a fold): then every
// triangle interpolates the same map, and a view's texture footprints follow from the plane and
// that map alone (passes/material/footprint_anisotropy.h bounds their anisotropy per view).
#include "engine/mesh/mesh.h"

#include <glm/glm.hpp>

#include <optional>

namespace texel {

struct PlanarUv {
    // Object space: a point of the plane and two orthonormal axes in it; a point's plane
    // coordinates are (dot(p - origin, axisA), dot(p - origin, axisB)).
    glm::dvec3 origin{0.0}, axisA{1, 0, 0}, axisB{0, 0, 1};
    glm::dvec2 lo{0.0}, hi{0.0};   // the vertices' extent in plane coordinates
    glm::dmat2 uvPerUnit{1.0};     // d uv / d (a, b): uv = uvPerUnit * (a, b) + uv at origin
};

// The mesh's plane and its uv map, or nothing: no uvs, no triangle with an area, a vertex off
// the plane by more than 1e-5 of the mesh's size, or a vertex's uv off the affine fit by more
// than 1e-5 of the uv range (a fold, a seam, a per-triangle atlas).
std::optional<PlanarUv> planarUvOf(const Mesh& mesh);

} // namespace texel
